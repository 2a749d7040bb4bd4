#include "render/chase_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include "render/overlay_draw.h"
#include "render/road_style.h"

namespace standoff::render {
namespace {

constexpr int kShift = 4;
constexpr double kOne = 1 << kShift;
constexpr double kPi = 3.14159265358979323846;
const int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Point fixed(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x * kOne)), static_cast<int>(std::lround(p.y * kOne))};
}

// An x of half-width `half` px at `centre`: the mark of a look a building hid.
void drawBlockedMark(cv::Mat& img, const cv::Point2d& centre, double half) {
  cv::line(img, fixed(centre + cv::Point2d(-half, -half)), fixed(centre + cv::Point2d(half, half)),
           style::kBlockedLook, 1, cv::LINE_AA, kShift);
  cv::line(img, fixed(centre + cv::Point2d(-half, half)), fixed(centre + cv::Point2d(half, -half)),
           style::kBlockedLook, 1, cv::LINE_AA, kShift);
}

cv::Scalar mix(const cv::Scalar& a, const cv::Scalar& b, double w) {  // w = weight of b
  return a * (1 - w) + b * w;
}

// Network extent: the file's convBoundary, or the lanes' bounding box when that is missing.
std::array<double, 4> networkExtent(const sumo_net::RoadNetwork& network) {
  auto b = network.boundary_m;
  if (b[2] > b[0] && b[3] > b[1]) return b;
  b = {1e300, 1e300, -1e300, -1e300};
  for (const auto& e : network.edges)
    for (const auto& l : e.lanes)
      for (const auto& p : l.shape) {
        b[0] = std::min(b[0], p.x());
        b[1] = std::min(b[1], p.y());
        b[2] = std::max(b[2], p.x());
        b[3] = std::max(b[3], p.y());
      }
  if (!(b[2] >= b[0])) b = {-500, -500, 500, 500};
  if (b[2] - b[0] < 1) b[2] = b[0] + 1;
  if (b[3] - b[1] < 1) b[3] = b[1] + 1;
  return b;
}

CameraView fitExtent(const std::array<double, 4>& b, cv::Size size, double padding_px) {
  const double w = b[2] - b[0], h = b[3] - b[1];
  const double m_per_px = std::max(w / std::max(1.0, size.width - 2 * padding_px),
                                   h / std::max(1.0, size.height - 2 * padding_px));
  return CameraView::centredOn({0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])}, m_per_px, size);
}

// Text with a dark halo, readable over roads.
void label(TextStamp& stamp, cv::Mat& img, const std::string& text, cv::Point at, double scale,
           cv::Scalar colour, int thickness = 1) {
  stamp.drawWithHalo(img, text, at, scale, colour, style::kGround, thickness);
}

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// Body-frame outline of a fixed-wing aircraft (x forward, y left), unit = glyph half-length.
const std::vector<Eigen::Vector2d>& aircraftOutline() {
  static const std::vector<Eigen::Vector2d> outline = [] {
    const std::vector<Eigen::Vector2d> half = {
        {1.0, 0.0},    {0.8, 0.1},    {0.25, 0.12}, {0.05, 0.95},  {-0.12, 0.95},
        {-0.15, 0.12}, {-0.68, 0.09}, {-0.8, 0.42}, {-0.94, 0.42}, {-0.9, 0.0}};
    std::vector<Eigen::Vector2d> full = half;
    for (int i = static_cast<int>(half.size()) - 2; i >= 1; --i) {
      full.emplace_back(half[i].x(), -half[i].y());
    }
    return full;
  }();
  return outline;
}

std::vector<cv::Point> placeShape(const std::vector<Eigen::Vector2d>& body, cv::Point2d centre,
                                  double heading, double scale_px) {
  // Pixel rows grow downwards, so a world heading psi is the pixel direction (cos, -sin).
  const double c = std::cos(heading), s = std::sin(heading);
  std::vector<cv::Point> points;
  points.reserve(body.size());
  for (const auto& b : body) {
    const double wx = b.x() * c - b.y() * s, wy = b.x() * s + b.y() * c;
    points.push_back(fixed({centre.x + scale_px * wx, centre.y - scale_px * wy}));
  }
  return points;
}

void dashedLine(cv::Mat& img, cv::Point2d a, cv::Point2d b, cv::Scalar colour, double dash_px) {
  const cv::Point2d d = b - a;
  const double length = std::hypot(d.x, d.y);
  if (length < 1) return;
  const int dashes = static_cast<int>(length / (2 * dash_px));
  for (int i = 0; i <= dashes; ++i) {
    const double s0 = 2 * i * dash_px / length, s1 = std::min(1.0, (2 * i + 1) * dash_px / length);
    if (s0 >= 1) break;
    cv::line(img, fixed(a + d * s0), fixed(a + d * s1), colour, 1, cv::LINE_AA, kShift);
  }
}

}  // namespace

PanelLayout PanelLayout::forPanel(cv::Size panel) {
  PanelLayout layout;
  layout.panel = panel;
  layout.ui_scale = panel.height / 720.0;
  layout.hud_height = std::max(48, static_cast<int>(std::lround(104 * layout.ui_scale)));
  return layout;
}

ChaseRenderer::ChaseRenderer(const sumo_net::RoadNetwork& network, cv::Size panel,
                             CameraMode camera, double camera_smoothing_s, bool show_inset,
                             const std::vector<std::vector<Eigen::Vector2d>>& buildings)
    : layout_(PanelLayout::forPanel(panel)),
      mode_(camera),
      show_inset_(show_inset),
      background_(network, buildings),
      has_buildings_(!buildings.empty()),
      follow_(layout_.viewport().size(), camera_smoothing_s, 28 * layout_.ui_scale),
      boundary_(networkExtent(network)) {
  whole_network_view_ = fitExtent(boundary_, layout_.viewport().size(), 12 * layout_.ui_scale);
  // Inset: the whole network in the HUD's right corner, aspect preserved.
  const double inset_h = layout_.hud_height - 10 * layout_.ui_scale;
  const double aspect = (boundary_[2] - boundary_[0]) / (boundary_[3] - boundary_[1]);
  const double inset_w = std::min(panel.width / 3.0, inset_h * aspect);
  const cv::Size inset_size(std::max(8, static_cast<int>(inset_w)),
                            std::max(8, static_cast<int>(std::min(inset_h, inset_w / aspect))));
  inset_view_ = fitExtent(boundary_, inset_size, 2);
  background_.draw(inset_view_, inset_, false);
}

CameraView ChaseRenderer::chooseView(const PanelScene& scene, double dt_video_s) {
  if (mode_ == CameraMode::kWholeNetwork) return whole_network_view_;
  std::vector<Eigen::Vector2d> keep = {scene.target_position};
  for (const auto& uav : scene.uavs) {
    if (!uav.lost) keep.push_back(uav.position);
  }
  return follow_.update(scene.estimate, scene.standoff_radius_m, keep, dt_video_s);
}

cv::Point2d ChaseRenderer::panelPixel(const Eigen::Vector2d& world) const {
  const cv::Point2d p = view_.toPixel(world);
  return {p.x, p.y + layout_.hud_height};
}

void ChaseRenderer::render(const PanelScene& scene, double dt_video_s, cv::Mat& panel) {
  panel.create(layout_.panel, CV_8UC3);  // a view of the right size is drawn in place
  const CameraView wanted = chooseView(scene, dt_video_s);
  cv::Mat viewport = panel(layout_.viewport());
  view_ = background_.render(wanted, viewport,
                             mode_ == CameraMode::kWholeNetwork || follow_.zoomSettled());
  drawScene(scene, viewport);
  drawScaleBar(viewport);
  drawNorthArrow(viewport);
  drawLegend(viewport);
  drawCaption(scene, viewport);
  drawHud(scene, panel);
}

void ChaseRenderer::drawScene(const PanelScene& scene, cv::Mat& img) {
  const double k = layout_.ui_scale;
  const double px_per_m = 1.0 / view_.m_per_px;

  // Desired standoff circle around the estimated target, and the estimate's 2-sigma ellipse.
  const cv::Point2d estimate = view_.toPixel(scene.estimate);
  const int circle_thickness = std::max(1, static_cast<int>(std::lround(1.5 * k)));
  if (circle_thickness >= 2) {
    strokeCircle(img, estimate, scene.standoff_radius_m * px_per_m, style::kStandoffCircle,
                 circle_thickness);
  } else {
    cv::circle(img, fixed(estimate),
               static_cast<int>(std::lround(scene.standoff_radius_m * px_per_m * kOne)),
               style::kStandoffCircle, 1, cv::LINE_AA, kShift);
  }

  // Slot spacing: where each UAV still flying should be on the circle, 2 pi / n apart in slot
  // order (slots are numbered counter-clockwise), anchored at the first one's current phase.
  // A tick in each UAV's colour; the gap between a glyph and its tick is its spacing error.
  std::vector<const UavScene*> alive;
  for (const auto& uav : scene.uavs)
    if (!uav.lost) alive.push_back(&uav);
  if (alive.size() >= 2) {
    const Eigen::Vector2d centre = scene.estimate;
    const Eigen::Vector2d first = alive.front()->position - centre;
    const double anchor = std::atan2(first.y(), first.x());
    for (std::size_t r = 0; r < alive.size(); ++r) {
      const double phase = anchor + 2 * kPi * static_cast<double>(r) / alive.size();
      const Eigen::Vector2d dir(std::cos(phase), std::sin(phase));
      const double inner = scene.standoff_radius_m - 7 * k * view_.m_per_px;
      const double outer = scene.standoff_radius_m + 7 * k * view_.m_per_px;
      cv::line(img, fixed(view_.toPixel(centre + inner * dir)),
               fixed(view_.toPixel(centre + outer * dir)), style::uavColour(alive[r]->index),
               std::max(1, static_cast<int>(std::lround(2 * k))), cv::LINE_AA, kShift);
    }
  }

  // Trails first (under everything that moves), fading from the UAV's colour to the ground.
  const int trail_thickness = std::max(1, static_cast<int>(std::lround(2 * k)));
  for (const auto& uav : scene.uavs) {
    const cv::Scalar colour = uav.lost ? style::kLost : style::uavColour(uav.index);
    const std::size_t n = uav.trail.size();
    trail_px_.clear();
    trail_colours_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      trail_px_.push_back(view_.toPixel(uav.trail[i]));
      if (i == 0) continue;
      const double age = static_cast<double>(n - i) / static_cast<double>(n);  // 1 old .. 0 new
      trail_colours_.push_back(mix(colour, style::kGround, 0.85 * age));
    }
    if (trail_thickness >= 2) {
      strokePolyline(img, trail_px_, trail_colours_, trail_thickness);
    } else {
      for (std::size_t i = 1; i < n; ++i) {
        cv::line(img, fixed(trail_px_[i - 1]), fixed(trail_px_[i]), trail_colours_[i - 1], 1,
                 cv::LINE_AA, kShift);
      }
    }
  }

  // Radar lines of sight: each UAV that detected the target this step.
  const cv::Point2d target = view_.toPixel(scene.target_position);
  for (const auto& uav : scene.uavs) {
    if (uav.lost) continue;
    if (uav.measured) {
      dashedLine(img, view_.toPixel(uav.position), target,
                 mix(style::uavColour(uav.index), style::kGround, 0.35), 6 * k);
    } else if (uav.blocked) {
      // A look a building hid: short dashes in the blocked colour, crossed at the UAV's end.
      const cv::Point2d from = view_.toPixel(uav.position);
      dashedLine(img, from, target, style::kBlockedLook, 2.5 * k);
      drawBlockedMark(img, from + 0.2 * (target - from), 5 * k);
    }
  }

  // Estimate: 2-sigma covariance ellipse and a cross. A few metres are a pixel or two at the
  // zoom that shows the whole circle: an ellipse smaller than the cross is drawn magnified, with
  // its shape kept and the factor written beside it.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scene.estimate_covariance);
  if (eig.info() == Eigen::Success && eig.eigenvalues().maxCoeff() > 0) {
    const Eigen::Vector2d major = eig.eigenvectors().col(1);
    double a = 2 * std::sqrt(std::max(0.0, eig.eigenvalues()(1))) * px_per_m;
    double b = 2 * std::sqrt(std::max(0.0, eig.eigenvalues()(0))) * px_per_m;
    const double smallest = 12 * k;
    const double magnified = a < smallest ? smallest / std::max(a, 1e-9) : 1.0;
    a *= magnified, b *= magnified;
    const double angle_deg = -std::atan2(major.y(), major.x()) * 180 / kPi;
    cv::ellipse(img, fixed(estimate),
                cv::Size(static_cast<int>(std::lround(std::max(a, 1.5) * kOne)),
                         static_cast<int>(std::lround(std::max(b, 1.5) * kOne))),
                angle_deg, 0, 360, style::kEstimate, 1, cv::LINE_AA, kShift);
    if (magnified > 1.05)
      label(
          ellipse_scale_label_, img, format("2-sigma x%.0f", magnified),
          cv::Point(static_cast<int>(estimate.x + a + 4 * k), static_cast<int>(estimate.y - 4 * k)),
          0.36 * k, style::kEstimate);
  }
  const double arm = 6 * k;
  cv::line(img, fixed(estimate + cv::Point2d(-arm, 0)), fixed(estimate + cv::Point2d(arm, 0)),
           style::kEstimate, 1, cv::LINE_AA, kShift);
  cv::line(img, fixed(estimate + cv::Point2d(0, -arm)), fixed(estimate + cv::Point2d(0, arm)),
           style::kEstimate, 1, cv::LINE_AA, kShift);

  // The other vehicles: pale boxes of their length, never smaller than a few pixels, so that
  // the traffic the car drives in shows at any zoom (the target's box is drawn over them).
  const double other_w = std::max(1.8 * px_per_m, 4 * k) / 2;
  for (const VehicleScene& v : scene.traffic) {
    const double other_l = std::max(v.length_m * px_per_m, 8 * k) / 2;
    const std::vector<Eigen::Vector2d> shape = {
        {other_l, other_w}, {other_l, -other_w}, {-other_l, -other_w}, {-other_l, other_w}};
    cv::fillConvexPoly(img, placeShape(shape, view_.toPixel(v.position), v.heading, 1.0),
                       style::kTraffic, cv::LINE_AA, kShift);
  }

  // The traffic lights in view: a dot where each link's path through the junction starts, in
  // the colour SUMO shows for it (an unlit or blinking link is left out).
  const int dot = static_cast<int>(std::lround(std::max(1.2 * px_per_m, 2.5 * k) * kOne));
  for (const SignalScene& light : scene.signals) {
    const cv::Scalar* colour = nullptr;
    switch (light.state) {
      case 'r':
      case 'u':
        colour = &style::kSignalStop;
        break;
      case 'y':
      case 'Y':
        colour = &style::kSignalAmber;
        break;
      case 'g':
      case 'G':
      case 's':
        colour = &style::kSignalGo;
        break;
      default:
        break;
    }
    if (colour)
      cv::circle(img, fixed(view_.toPixel(light.position)), dot, *colour, cv::FILLED, cv::LINE_AA,
                 kShift);
  }

  // Target car: an oriented box, at least a readable size whatever the zoom.
  const double car_l = std::max(4.6 * px_per_m, 20 * k) / 2,
               car_w = std::max(1.9 * px_per_m, 10 * k) / 2;
  const std::vector<Eigen::Vector2d> box = {{1, 1}, {1, -1}, {-1, -1}, {-1, 1}};
  std::vector<Eigen::Vector2d> body;
  for (const auto& c : box) body.emplace_back(c.x() * car_l, c.y() * car_w);
  const auto car = placeShape(body, target, scene.target_heading, 1.0);
  cv::fillConvexPoly(img, car, style::kTarget, cv::LINE_AA, kShift);
  cv::polylines(img, car, true, cv::Scalar(240, 240, 240), 1, cv::LINE_AA, kShift);
  const std::vector<Eigen::Vector2d> windscreen = {{car_l * 0.55, car_w * 0.8},
                                                   {car_l * 0.55, -car_w * 0.8}};
  const auto ws = placeShape(windscreen, target, scene.target_heading, 1.0);
  cv::line(img, ws[0], ws[1], cv::Scalar(240, 240, 240), 1, cv::LINE_AA, kShift);

  // UAVs: aircraft glyphs pointing along their heading.
  if (uav_labels_.size() < scene.uavs.size()) uav_labels_.resize(scene.uavs.size());
  for (std::size_t i = 0; i < scene.uavs.size(); ++i) {
    const UavScene& uav = scene.uavs[i];
    const cv::Scalar colour = uav.lost ? style::kLost : style::uavColour(uav.index);
    const auto glyph =
        placeShape(aircraftOutline(), view_.toPixel(uav.position), uav.heading, 16 * k);
    cv::fillPoly(img, std::vector<std::vector<cv::Point>>{glyph}, colour, cv::LINE_AA, kShift);
    cv::polylines(img, glyph, true, style::kCasing, 1, cv::LINE_AA, kShift);
    const cv::Point2d p = view_.toPixel(uav.position);
    label(uav_labels_[i], img,
          uav.lost ? "UAV" + std::to_string(uav.index + 1) + " lost"
                   : "UAV" + std::to_string(uav.index + 1),
          cv::Point(static_cast<int>(p.x + 15 * k), static_cast<int>(p.y - 10 * k)), 0.42 * k,
          uav.lost ? style::kLost : style::kText);
  }
}

void ChaseRenderer::drawScaleBar(cv::Mat& img) {
  const double k = layout_.ui_scale;
  const double wanted_m = 140 * k * view_.m_per_px;
  static const double steps[] = {1,   2,    5,    10,   20,    50,    100,   200,
                                 500, 1000, 2000, 5000, 10000, 20000, 50000, 100000};
  double length_m = steps[0];
  for (double s : steps) {
    if (s <= wanted_m) length_m = s;
  }
  const int length_px = static_cast<int>(std::lround(length_m / view_.m_per_px));
  const int x0 = static_cast<int>(16 * k), y0 = img.rows - static_cast<int>(18 * k);
  const int tick = static_cast<int>(5 * k);
  const std::vector<cv::Point2d> bar = {cv::Point2d(x0, y0 - tick), cv::Point2d(x0, y0),
                                        cv::Point2d(x0 + length_px, y0),
                                        cv::Point2d(x0 + length_px, y0 - tick)};
  strokePolyline(img, bar, style::kGround, 4);
  strokePolyline(img, bar, style::kText, 2);
  const std::string text =
      length_m >= 1000 ? format("%.0f km", length_m / 1000) : format("%.0f m", length_m);
  label(scale_label_, img, text, {x0 + 4, y0 - tick - static_cast<int>(4 * k)}, 0.45 * k,
        style::kText);
}

void ChaseRenderer::drawNorthArrow(cv::Mat& img) {
  const double k = layout_.ui_scale;
  const cv::Point2d base(img.cols - 26 * k, img.rows - 18 * k);
  const double len = 30 * k;
  const std::vector<cv::Point> arrow = {
      fixed(base + cv::Point2d(0, -len)), fixed(base + cv::Point2d(7 * k, 0)),
      fixed(base + cv::Point2d(0, -7 * k)), fixed(base + cv::Point2d(-7 * k, 0))};
  cv::fillConvexPoly(img, arrow, style::kText, cv::LINE_AA, kShift);
  cv::polylines(img, arrow, true, style::kCasing, 1, cv::LINE_AA, kShift);
  label(north_label_, img, "N",
        cv::Point(static_cast<int>(base.x - 6 * k), static_cast<int>(base.y - len - 6 * k)),
        0.5 * k, style::kText, 1);
}

void ChaseRenderer::drawLegend(cv::Mat& img) {
  const double k = layout_.ui_scale;
  // With buildings (radar.occlusion) two more marks come before the err line.
  static const char* const kItems[] = {"true target",
                                       "estimate, 2-sigma ellipse",
                                       "UAV slot on the circle",
                                       "other vehicles",
                                       "building",
                                       "look blocked by a building",
                                       "err = | |UAV - true target| - r_d |"};
  const int count = has_buildings_ ? 7 : 5;
  const int line_h = static_cast<int>(std::lround(15 * k));
  const int x0 = static_cast<int>(std::lround(8 * k)), y0 = static_cast<int>(std::lround(8 * k));
  const int text_x = x0 + static_cast<int>(std::lround(22 * k));
  const cv::Rect box(x0 - 4, y0 - 4, static_cast<int>(std::lround(225 * k)),
                     static_cast<int>(count * line_h + 8));
  cv::Mat area = img(box & cv::Rect(0, 0, img.cols, img.rows));
  area.convertTo(area, -1, 0.45);  // darkened in place, so the legend reads over any road
  for (int row = 0; row < count; ++row) {
    const int i = row == count - 1 ? 6 : row;  // the err line is always last
    const cv::Point2d mark(x0 + 8 * k, y0 + (row + 0.5) * line_h);
    switch (i) {
      case 0:
        cv::rectangle(img, fixed(mark + cv::Point2d(-6 * k, -3 * k)),
                      fixed(mark + cv::Point2d(6 * k, 3 * k)), style::kTarget, cv::FILLED,
                      cv::LINE_AA, kShift);
        break;
      case 1:
        cv::ellipse(img, fixed(mark),
                    cv::Size(static_cast<int>(7 * k * kOne), static_cast<int>(4 * k * kOne)), 0, 0,
                    360, style::kEstimate, 1, cv::LINE_AA, kShift);
        cv::line(img, fixed(mark + cv::Point2d(-3 * k, 0)), fixed(mark + cv::Point2d(3 * k, 0)),
                 style::kEstimate, 1, cv::LINE_AA, kShift);
        break;
      case 2:
        cv::line(img, fixed(mark + cv::Point2d(0, -5 * k)), fixed(mark + cv::Point2d(0, 5 * k)),
                 style::uavColour(0), std::max(1, static_cast<int>(std::lround(2 * k))),
                 cv::LINE_AA, kShift);
        break;
      case 3:
        cv::rectangle(img, fixed(mark + cv::Point2d(-5 * k, -2 * k)),
                      fixed(mark + cv::Point2d(5 * k, 2 * k)), style::kTraffic, cv::FILLED,
                      cv::LINE_AA, kShift);
        break;
      case 4:
        cv::rectangle(img, fixed(mark + cv::Point2d(-5 * k, -4 * k)),
                      fixed(mark + cv::Point2d(5 * k, 4 * k)), style::kBuilding, cv::FILLED,
                      cv::LINE_AA, kShift);
        break;
      case 5:
        cv::line(img, fixed(mark + cv::Point2d(-7 * k, 0)), fixed(mark + cv::Point2d(7 * k, 0)),
                 style::kBlockedLook, 1, cv::LINE_AA, kShift);
        drawBlockedMark(img, mark, 3 * k);
        break;
      default:
        break;
    }
    legend_labels_[i].draw(img, kItems[i],
                           cv::Point(i == 6 ? x0 : text_x, static_cast<int>(mark.y + 4 * k)),
                           0.36 * k, style::kTextDim);
  }
}

void ChaseRenderer::drawCaption(const PanelScene& scene, cv::Mat& img) {
  if (scene.caption.empty()) return;
  const double k = layout_.ui_scale;
  const double scale = 0.38 * k;
  const int width = cv::getTextSize(scene.caption, kFont, scale, 1, nullptr).width;
  label(caption_label_, img, scene.caption,
        cv::Point((img.cols - width) / 2, img.rows - static_cast<int>(std::lround(8 * k))), scale,
        style::kTextDim);
}

void ChaseRenderer::drawHud(const PanelScene& scene, cv::Mat& panel) {
  const double k = layout_.ui_scale;
  cv::Mat hud = panel(cv::Rect(0, 0, layout_.panel.width, layout_.hud_height));
  hud.setTo(style::kHudBackground);
  cv::line(hud, {0, hud.rows - 1}, {hud.cols - 1, hud.rows - 1}, cv::Scalar(70, 70, 70), 1);

  int inset_left = hud.cols;
  if (show_inset_) {
    const int margin = static_cast<int>(5 * k);
    const cv::Rect where(hud.cols - inset_.cols - margin, margin, inset_.cols, inset_.rows);
    inset_left = where.x;
    inset_.copyTo(hud(where));
    cv::Mat inset = hud(where);
    // The camera's footprint and the target on the overview.
    const cv::Point2d a = inset_view_.toPixel(view_.toWorld({0, 0}));
    const cv::Point2d b =
        inset_view_.toPixel(view_.toWorld({double(view_.size.width), double(view_.size.height)}));
    cv::rectangle(inset, fixed(a), fixed(b), style::kText, 1, cv::LINE_AA, kShift);
    cv::circle(inset, fixed(inset_view_.toPixel(scene.target_position)),
               static_cast<int>(3 * k * kOne), style::kTarget, cv::FILLED, cv::LINE_AA, kShift);
    cv::rectangle(hud, where, cv::Scalar(90, 90, 90), 1);
  }

  const int x = static_cast<int>(12 * k);
  const int line_h = static_cast<int>(21 * k);
  int y = static_cast<int>(27 * k);
  const std::string title = upper(scene.law);
  hud_title_.draw(hud, title, {x, y}, 0.75 * k, style::kText, 2);
  int title_w = cv::getTextSize(title, kFont, 0.75 * k, 2, nullptr).width;
  hud_time_.draw(hud, format("t = %.1f s", scene.t), {x + title_w + static_cast<int>(16 * k), y},
                 0.55 * k, style::kText);
  y += line_h + static_cast<int>(2 * k);
  const double speed = scene.target_velocity.norm();
  hud_speed_.draw(hud, format("target %.1f m/s", speed) + format("  (%.0f km/h)", speed * 3.6),
                  {x, y}, 0.48 * k, style::kTextDim);
  y += line_h;
  hud_phase_.draw(hud, format("phase gap %.1f deg", scene.phase_deg), {x, y}, 0.48 * k,
                  style::kTextDim);
  y += line_h;
  // Each UAV's standoff error, in its own colour, as many per line as fit left of the inset.
  int cx = x;
  const int column_w = static_cast<int>(150 * k);
  if (hud_errors_.size() < scene.uavs.size()) hud_errors_.resize(scene.uavs.size());
  for (std::size_t i = 0; i < scene.uavs.size(); ++i) {
    const UavScene& uav = scene.uavs[i];
    if (cx + column_w > inset_left - 4 && cx > x) {
      cx = x;
      y += line_h;
    }
    if (y > hud.rows - 4) break;
    const std::string name = "UAV" + std::to_string(uav.index + 1);
    const std::string text =
        uav.lost ? name + " LOST" : name + format(" err %.1f m", uav.standoff_error_m);
    hud_errors_[i].draw(hud, text, {cx, y}, 0.48 * k,
                        uav.lost ? style::kLost : style::uavColour(uav.index));
    cx += column_w;
  }
}

}  // namespace standoff::render
