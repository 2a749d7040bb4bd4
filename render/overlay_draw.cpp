#include "render/overlay_draw.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace standoff::render {
namespace {

const int kFont = cv::FONT_HERSHEY_SIMPLEX;

struct Colour {
  int b, g, r;
  explicit Colour(const cv::Scalar& s)
      : b(cv::saturate_cast<uchar>(s[0])),
        g(cv::saturate_cast<uchar>(s[1])),
        r(cv::saturate_cast<uchar>(s[2])) {}
};

// p += (c - p) * weight / 256, rounded; weight in 0..256 (256: p = c).
inline void blend(uchar* p, const Colour& c, int weight) {
  p[0] = static_cast<uchar>(p[0] + (((c.b - p[0]) * weight + 128) >> 8));
  p[1] = static_cast<uchar>(p[1] + (((c.g - p[1]) * weight + 128) >> 8));
  p[2] = static_cast<uchar>(p[2] + (((c.r - p[2]) * weight + 128) >> 8));
}

// Distance from the centre line at which coverage reaches 0. OpenCV's anti-aliased thick line (a
// polygon of half-width t/2 whose edges are 1 px anti-aliased lines) covers every pixel within t/2
// of the centre line fully and ~0.22 of one at t/2 + 1 (measured for t = 2 and 4, any sub-pixel
// offset), i.e. it looks t + 1.5 px wide: the same profile here.
inline double coverageReach(double thickness) { return 0.5 * thickness + 1.25; }

inline int coverageWeight(double coverage) {
  return coverage >= 1 ? 256 : static_cast<int>(coverage * 256 + 0.5);
}

struct Segment {
  cv::Point2d a, d;    // start and (end - start)
  double inv_length2;  // 1 / |d|^2; 0 for a point, whose distance is then to `a`

  Segment(const cv::Point2d& from, const cv::Point2d& to) : a(from), d(to - from) {
    const double l2 = d.dot(d);
    inv_length2 = l2 > 1e-18 ? 1 / l2 : 0;
  }
  double distance2(double x, double y) const {
    const double px = x - a.x, py = y - a.y;
    const double t = std::clamp((px * d.x + py * d.y) * inv_length2, 0.0, 1.0);
    const double ex = px - t * d.x, ey = py - t * d.y;
    return ex * ex + ey * ey;
  }
};

// colours: one per segment when per_segment, else colours[0] for all.
void stroke(cv::Mat& img, const std::vector<cv::Point2d>& points, const cv::Scalar* colours,
            bool per_segment, double thickness) {
  CV_Assert(img.type() == CV_8UC3);
  const std::size_t n = points.size();
  if (n < 2 || img.empty()) return;
  const double reach = coverageReach(thickness);
  const double reach2 = reach * reach;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const cv::Point2d& a = points[i];
    const cv::Point2d& b = points[i + 1];
    const double x_lo = std::min(a.x, b.x) - reach, x_hi = std::max(a.x, b.x) + reach;
    const double y_lo = std::min(a.y, b.y) - reach, y_hi = std::max(a.y, b.y) + reach;
    if (!(x_hi >= 0 && y_hi >= 0 && x_lo <= img.cols - 1 && y_lo <= img.rows - 1)) continue;
    const int x0 = std::max(0, static_cast<int>(std::ceil(x_lo)));
    const int x1 = std::min(img.cols - 1, static_cast<int>(std::floor(x_hi)));
    const int y0 = std::max(0, static_cast<int>(std::ceil(y_lo)));
    const int y1 = std::min(img.rows - 1, static_cast<int>(std::floor(y_hi)));

    const Segment s(a, b);
    // The neighbours share the round join: a pixel there is drawn by the nearer segment only
    // (ties to the earlier), so the join is not blended twice.
    const bool has_prev = i > 0, has_next = i + 2 < n;
    const Segment prev = has_prev ? Segment(points[i - 1], a) : s;
    const Segment next = has_next ? Segment(b, points[i + 2]) : s;
    const Colour colour(colours[per_segment ? i : 0]);

    // Only the strip |normal . (p - a)| < reach can be covered: per row, its x interval.
    const double length = std::sqrt(s.d.dot(s.d));
    const double nx = length > 0 ? -s.d.y / length : 0, ny = length > 0 ? s.d.x / length : 0;
    for (int y = y0; y <= y1; ++y) {
      int lo = x0, hi = x1;
      if (std::abs(nx) > 1e-9) {
        const double c = ny * (y - a.y);
        double xa = a.x + (-reach - c) / nx, xb = a.x + (reach - c) / nx;
        if (xa > xb) std::swap(xa, xb);
        lo = std::max(lo, static_cast<int>(std::ceil(xa)));
        hi = std::min(hi, static_cast<int>(std::floor(xb)));
      }
      uchar* row = img.ptr<uchar>(y);
      for (int x = lo; x <= hi; ++x) {
        const double d2 = s.distance2(x, y);
        if (d2 >= reach2) continue;
        if (has_prev && prev.distance2(x, y) <= d2) continue;
        if (has_next && next.distance2(x, y) < d2) continue;
        blend(row + 3 * x, colour, coverageWeight(reach - std::sqrt(d2)));
      }
    }
  }
}

// img += colour * mask / 255 at `top_left`, clipped to img.
void blendMask(cv::Mat& img, const cv::Mat& mask, cv::Point top_left, const cv::Scalar& colour) {
  const cv::Rect area = cv::Rect(top_left, mask.size()) & cv::Rect(0, 0, img.cols, img.rows);
  const Colour c(colour);
  for (int y = area.y; y < area.y + area.height; ++y) {
    const uchar* m = mask.ptr<uchar>(y - top_left.y) - top_left.x;
    uchar* row = img.ptr<uchar>(y);
    for (int x = area.x; x < area.x + area.width; ++x) {
      if (m[x] == 0) continue;
      // Weight m / 255 on the 0..256 scale, so a full 255 replaces the pixel.
      blend(row + 3 * x, c, (m[x] * 257 + 128) >> 8);
    }
  }
}

}  // namespace

void strokePolyline(cv::Mat& img, const std::vector<cv::Point2d>& points,
                    const std::vector<cv::Scalar>& segment_colours, double thickness) {
  CV_Assert(points.size() < 2 || segment_colours.size() + 1 >= points.size());
  stroke(img, points, segment_colours.data(), true, thickness);
}

void strokePolyline(cv::Mat& img, const std::vector<cv::Point2d>& points, const cv::Scalar& colour,
                    double thickness) {
  stroke(img, points, &colour, false, thickness);
}

void strokeCircle(cv::Mat& img, cv::Point2d centre, double radius_px, const cv::Scalar& colour,
                  double thickness) {
  CV_Assert(img.type() == CV_8UC3);
  const double reach = coverageReach(thickness);
  const double outer = radius_px + reach, inner = radius_px - reach;
  if (!(outer > 0)) return;
  const int y0 = std::max(0, static_cast<int>(std::ceil(centre.y - outer)));
  const int y1 = std::min(img.rows - 1, static_cast<int>(std::floor(centre.y + outer)));
  const Colour c(colour);
  auto span = [&](uchar* row, double dy, double from, double to) {
    const int lo = std::max(0, static_cast<int>(std::ceil(from)));
    const int hi = std::min(img.cols - 1, static_cast<int>(std::floor(to)));
    for (int x = lo; x <= hi; ++x) {
      const double dx = x - centre.x;
      const double coverage = reach - std::abs(std::sqrt(dx * dx + dy * dy) - radius_px);
      if (coverage > 0) blend(row + 3 * x, c, coverageWeight(coverage));
    }
  };
  // Per row, the ring is one span (above and below the hole) or two (left and right of it).
  for (int y = y0; y <= y1; ++y) {
    const double dy = y - centre.y;
    const double xo = std::sqrt(std::max(0.0, outer * outer - dy * dy));
    uchar* row = img.ptr<uchar>(y);
    if (inner > 0 && std::abs(dy) < inner) {
      const double xi = std::sqrt(inner * inner - dy * dy);
      span(row, dy, centre.x - xo, centre.x - xi);
      span(row, dy, centre.x + xi, centre.x + xo);
    } else {
      span(row, dy, centre.x - xo, centre.x + xo);
    }
  }
}

void TextStamp::prepare(const std::string& text, double scale, int thickness, bool halo) {
  if (!text_mask_.empty() && text == text_ && scale == scale_ && thickness == thickness_ &&
      halo == halo_) {
    return;
  }
  text_ = text;
  scale_ = scale;
  thickness_ = thickness;
  halo_ = halo;
  ++rasterisations_;
  const int outer = halo ? thickness + 2 : thickness;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, outer, &baseline);
  // Round caps and anti-aliasing reach past getTextSize's box; the masks are cropped below.
  const int pad = 2 * outer + 4;
  const cv::Point origin(pad, pad + size.height);
  const cv::Size canvas(size.width + 2 * pad, size.height + baseline + 2 * pad);
  // Same colour drawn twice composes as alpha does, so stroke overlaps inside the mask blend like
  // the overlapping strokes of a direct cv::putText.
  cv::Mat text_full = cv::Mat::zeros(canvas, CV_8UC1);
  cv::putText(text_full, text, origin, kFont, scale, cv::Scalar(255), thickness, cv::LINE_AA);
  cv::Mat halo_full;
  if (halo) {
    halo_full = cv::Mat::zeros(canvas, CV_8UC1);
    cv::putText(halo_full, text, origin, kFont, scale, cv::Scalar(255), outer, cv::LINE_AA);
  }
  cv::Rect used = cv::boundingRect(halo ? halo_full : text_full);
  if (used.empty()) used = cv::Rect(0, 0, 1, 1);  // blank text: a one-pixel empty mask
  text_mask_ = text_full(used).clone();
  halo_mask_ = halo ? halo_full(used).clone() : cv::Mat();
  offset_ = used.tl() - origin;
}

void TextStamp::draw(cv::Mat& img, const std::string& text, cv::Point origin, double scale,
                     const cv::Scalar& colour, int thickness) {
  CV_Assert(img.type() == CV_8UC3);
  prepare(text, scale, thickness, false);
  blendMask(img, text_mask_, origin + offset_, colour);
}

void TextStamp::drawWithHalo(cv::Mat& img, const std::string& text, cv::Point origin, double scale,
                             const cv::Scalar& colour, const cv::Scalar& halo_colour,
                             int thickness) {
  CV_Assert(img.type() == CV_8UC3);
  prepare(text, scale, thickness, true);
  blendMask(img, halo_mask_, origin + offset_, halo_colour);
  blendMask(img, text_mask_, origin + offset_, colour);
}

}  // namespace standoff::render
