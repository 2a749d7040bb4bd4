#include "tracking/road_hypothesis.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "tracking/angles.h"
#include "tracking/singer_model.h"

namespace standoff::tracking {
namespace {

constexpr double kLog2Pi = 1.8378770664093453;
// Variance kept on a stopped car's speed and acceleration so that the IMM's mixed covariances
// stay positive definite; far below anything a radar at 500 m can see.
constexpr double kStoppedFloor = 1e-4;
// Heading error of the map's lanes against the car's velocity (lanes are polylines, cars drift
// across them) [rad], and the acceleration across the lane that the along-road state ignores
// (the centripetal part through bends) [m/s^2]: floors of the Cartesian covariance.
constexpr double kHeadingSigma = 0.05;
constexpr double kCrossAccelerationSigma = 1.0;

double logSumExp(double a, double b) {
  const double m = std::max(a, b);
  if (m == -std::numeric_limits<double>::infinity()) return m;
  return m + std::log(std::exp(a - m) + std::exp(b - m));
}

double logForwardProbability(const AlongEstimate& e) {
  return std::log(std::max(forwardProbability(e), 1e-300));
}

// One model's update; returns its log likelihood (-inf when the geometry is degenerate).
double updateModel(const RoadMap& map, int lane, double lateral_variance, const Measurement& z,
                   const Eigen::Vector2d& uav_pos, const Eigen::Matrix2d& R, AlongEstimate& e) {
  const LanePose pose = map.pointAt(lane, e.x(0));
  const Eigen::Vector2d d = pose.position - uav_pos;
  const double r2 = d.squaredNorm();
  const double r = std::sqrt(r2);
  if (!(r > 1e-6)) return -std::numeric_limits<double>::infinity();
  Eigen::Matrix2d Jp;  // d(range, azimuth) / d(position)
  Jp << d.x() / r, d.y() / r, -d.y() / r2, d.x() / r2;
  const Eigen::Vector2d normal(-pose.tangent.y(), pose.tangent.x());
  const Eigen::Vector2d h_s = Jp * pose.tangent;
  const Eigen::Vector2d h_lateral = Jp * normal;
  const Eigen::Vector2d innovation(z.range_m - r,
                                   wrapAngle(z.azimuth_rad - std::atan2(d.y(), d.x())));

  // H = [h_s 0 0]: only the arc position is seen, so P H^T is P's first column times h_s^T.
  Eigen::Matrix<double, 3, 2> PH;
  PH.col(0) = e.P.col(0) * h_s.x();
  PH.col(1) = e.P.col(0) * h_s.y();
  Eigen::Matrix2d S =
      e.P(0, 0) * h_s * h_s.transpose() + R + lateral_variance * h_lateral * h_lateral.transpose();
  S = 0.5 * (S + S.transpose()).eval();
  const Eigen::LLT<Eigen::Matrix2d> llt(S);
  if (llt.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  const double nis = innovation.dot(llt.solve(innovation));
  const Eigen::Matrix2d L = llt.matrixL();
  const double log_det = 2.0 * std::log(L(0, 0) * L(1, 1));

  const Eigen::Matrix<double, 3, 2> K = llt.solve(PH.transpose()).transpose();
  e.x += K * innovation;
  Eigen::Matrix<double, 2, 3> H = Eigen::Matrix<double, 2, 3>::Zero();
  H.col(0) = h_s;
  const AlongMatrix I_KH = AlongMatrix::Identity() - K * H;
  const Eigen::Matrix2d R_eff = S - e.P(0, 0) * h_s * h_s.transpose();
  e.P = I_KH * e.P * I_KH.transpose() + K * R_eff * K.transpose();
  e.P = 0.5 * (e.P + e.P.transpose()).eval();
  return -0.5 * nis - kLog2Pi - 0.5 * log_det;
}

}  // namespace

AlongEstimate RoadHypothesis::combined() const {
  AlongEstimate out;
  out.x.setZero();
  for (int j = 0; j < kRoadModels; ++j) out.x += probability[j] * model[j].x;
  out.P.setZero();
  for (int j = 0; j < kRoadModels; ++j) {
    const AlongVector d = model[j].x - out.x;
    out.P += probability[j] * (model[j].P + d * d.transpose());
  }
  return out;
}

std::string FreeFlowOptions::validate() const {
  auto probability = [](double p) { return p >= 0 && p <= 1; };
  if (!(accel_mps2 >= 0 && accel_mps2 <= 10)) return "free_flow.accel_mps2 must be in [0, 10]";
  if (!(alpha > 0 && alpha <= 100)) return "free_flow.alpha must be in (0, 100]";
  if (!(sigma_a > 0 && sigma_a <= 100)) return "free_flow.sigma_a must be in (0, 100]";
  if (!probability(p_to_free)) return "free_flow.p_to_free must be in [0, 1]";
  if (!probability(p_to_cruise)) return "free_flow.p_to_cruise must be in [0, 1]";
  if (!probability(p_to_manoeuvre)) return "free_flow.p_to_manoeuvre must be in [0, 1]";
  if (!probability(pull_away_share)) return "free_flow.pull_away_share must be in [0, 1]";
  return {};
}

double freeRoadAcceleration(double a_max, double v, double v_limit) {
  const double ratio = std::max(0.0, v) / v_limit;
  return a_max * (1.0 - ratio * ratio * ratio * ratio);
}

AlongModels makeAlongModels(const AlongModelOptions& o) {
  AlongModels m;
  m.Ts = o.Ts;
  m.stop_speed_mps = o.stop_speed_mps;
  m.F[kCruise] = m.F[kManoeuvre] = singerAxisTransition(o.Ts, o.alpha);
  m.Q[kCruise] = singerAxisProcessNoise(o.Ts, o.alpha, o.cruise_sigma_a);
  m.Q[kManoeuvre] = singerAxisProcessNoise(o.Ts, o.alpha, o.manoeuvre_sigma_a);
  m.F[kStopped] = AlongMatrix::Zero();
  m.F[kStopped](0, 0) = 1.0;
  const double creep = o.creep_sigma_m * o.creep_sigma_m;
  m.Q[kStopped] = AlongVector(creep, kStoppedFloor, kStoppedFloor).asDiagonal();
  const FreeFlowOptions& free = o.free_flow;
  m.F[kFreeFlow] = singerAxisTransition(o.Ts, free.alpha);
  m.Q[kFreeFlow] = singerAxisProcessNoise(o.Ts, free.alpha, free.sigma_a);
  m.free_accel_mps2 = free.accel_mps2;
  const double a = o.p_cruise_to_manoeuvre, c = o.p_manoeuvre_to_cruise;
  const double b = o.p_move_to_stop, d = o.p_stop_to_move, f = free.p_to_free;
  const double g = free.p_to_cruise, h = free.p_to_manoeuvre, q = free.pull_away_share;
  m.pull_away_mean_mps2 = o.pull_away_mean_mps2;
  m.pull_away_variance = o.pull_away_sigma_mps2 * o.pull_away_sigma_mps2;
  m.transition << 1.0 - a - b - f, a, b, f,  //
      c, 1.0 - c - b - f, b, f,              //
      0.0, d * (1.0 - q), 1.0 - d, d * q,    //
      g, h, b, 1.0 - g - h - b;
  return m;
}

AlongVector freeFlowStep(const AlongModels& models, const AlongVector& x, double v_limit,
                         AlongMatrix* jacobian) {
  const AlongMatrix& F = models.F[kFreeFlow];
  const double T = models.Ts;
  const double u = freeRoadAcceleration(models.free_accel_mps2, x(1), v_limit);
  const AlongVector held(0.5 * T * T, T, 1.0);  // what a constant acceleration adds per m/s^2
  const AlongVector drift = held - F.col(2);
  if (jacobian) {
    const double ratio = std::max(0.0, x(1)) / v_limit;
    const double ratio3 = ratio * ratio * ratio;
    const double du_dv = x(1) > 0 ? -4.0 * models.free_accel_mps2 * ratio3 / v_limit : 0.0;
    *jacobian = F;
    jacobian->col(1) += drift * du_dv;
  }
  return F * x + drift * u;
}

namespace {

// The transition matrix of this hypothesis: a moving model reaches the stopped one only with
// the probability that its speed is nearly zero; the rest of that mass stays where it is.
Eigen::Matrix4d stateTransition(const AlongModels& models, const RoadHypothesis& h,
                                double p_stop_to_move) {
  Eigen::Matrix4d T = models.transition;
  if (p_stop_to_move >= 0) {
    // The same split of a pull-away between the manoeuvre and free-flow models.
    const double moving = T(kStopped, kManoeuvre) + T(kStopped, kFreeFlow);
    const double free_share = moving > 0 ? T(kStopped, kFreeFlow) / moving : 0.0;
    const double p = std::min(1.0, p_stop_to_move);
    T.row(kStopped).setZero();
    T(kStopped, kManoeuvre) = p * (1.0 - free_share);
    T(kStopped, kFreeFlow) = p * free_share;
    T(kStopped, kStopped) = 1.0 - p;
  }
  for (int i : {kCruise, kManoeuvre, kFreeFlow}) {
    const double v = h.model[i].x(1);
    const double sigma = std::sqrt(2.0 * std::max(h.model[i].P(1, 1), 1e-9));
    const double slow = 0.5 * (std::erfc((v - models.stop_speed_mps) / sigma) -
                               std::erfc((v + models.stop_speed_mps) / sigma));
    const double stays_moving = T(i, kStopped) * (1.0 - std::clamp(slow, 0.0, 1.0));
    T(i, kStopped) -= stays_moving;
    T(i, i) += stays_moving;
  }
  return T;
}

}  // namespace

void predictHypothesis(const AlongModels& models, RoadHypothesis& h, double v_limit,
                       double p_stop_to_move) {
  const Eigen::Matrix4d T = stateTransition(models, h, p_stop_to_move);
  // The stopped model's state as the moving models take it over: a stopped car can only pull
  // away forwards. Every other model is taken over as it is.
  AlongEstimate pulling_away = h.model[kStopped];
  pulling_away.x(2) = models.pull_away_mean_mps2;
  pulling_away.P(2, 2) += models.pull_away_variance;
  AlongEstimate mixed[kRoadModels];
  double predicted[kRoadModels];
  for (int j = 0; j < kRoadModels; ++j) {
    predicted[j] = 0;
    for (int i = 0; i < kRoadModels; ++i) predicted[j] += T(i, j) * h.probability[i];
    mixed[j].x.setZero();
    mixed[j].P.setZero();
    if (predicted[j] <= 0) {
      mixed[j] = h.model[j];
      continue;
    }
    auto from = [&](int i) -> const AlongEstimate& {
      return j != kStopped && i == kStopped ? pulling_away : h.model[i];
    };
    for (int i = 0; i < kRoadModels; ++i)
      mixed[j].x += T(i, j) * h.probability[i] / predicted[j] * from(i).x;
    for (int i = 0; i < kRoadModels; ++i) {
      const AlongVector d = from(i).x - mixed[j].x;
      mixed[j].P += T(i, j) * h.probability[i] / predicted[j] * (from(i).P + d * d.transpose());
    }
  }
  for (int j = 0; j < kRoadModels; ++j) {
    if (j == kFreeFlow && v_limit > 0) {
      AlongMatrix J;
      h.model[j].x = freeFlowStep(models, mixed[j].x, v_limit, &J);
      h.model[j].P = J * mixed[j].P * J.transpose() + models.Q[j];
    } else {
      h.model[j].x = models.F[j] * mixed[j].x;
      h.model[j].P = models.F[j] * mixed[j].P * models.F[j].transpose() + models.Q[j];
    }
    h.probability[j] = predicted[j];
  }
}

double updateHypothesis(const RoadMap& map, double lateral_variance, const Measurement& z,
                        const Eigen::Vector2d& uav_pos, const Eigen::Matrix2d& R,
                        RoadHypothesis& h) {
  double log_joint[kRoadModels];
  for (int j = 0; j < kRoadModels; ++j) {
    // With the prior truncated to v >= 0, the likelihood of the return is the untruncated one
    // times the truncated mass after the update over the mass before it.
    const double log_prior_forward = j != kStopped ? logForwardProbability(h.model[j]) : 0.0;
    double log_l = updateModel(map, h.lane, lateral_variance, z, uav_pos, R, h.model[j]);
    if (j != kStopped) log_l += logForwardProbability(h.model[j]) - log_prior_forward;
    log_joint[j] = std::log(std::max(h.probability[j], 1e-300)) + log_l;
  }
  double log_total = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < kRoadModels; ++j) log_total = logSumExp(log_total, log_joint[j]);
  if (!std::isfinite(log_total)) return log_total;
  for (int j = 0; j < kRoadModels; ++j) h.probability[j] = std::exp(log_joint[j] - log_total);
  return log_total;
}

AlongEstimate alongLane(const RoadMap& map, int lane, double s, const Track& planar) {
  const Eigen::Vector2d t = map.pointAt(lane, s).tangent;
  Eigen::Matrix<double, 3, 6> G = Eigen::Matrix<double, 3, 6>::Zero();
  for (int k = 0; k < 3; ++k) {
    G(k, kPosX + k) = t.x();
    G(k, kPosY + k) = t.y();
  }
  AlongEstimate e;
  e.x = G * planar.x;
  e.x(0) = s;
  e.P = G * planar.P * G.transpose();
  return e;
}

double forwardProbability(const AlongEstimate& e) {
  return 0.5 * std::erfc(-e.x(1) / std::sqrt(2.0 * std::max(e.P(1, 1), 1e-9)));
}

AlongEstimate blend(const AlongEstimate& a, const AlongEstimate& b, double beta) {
  AlongEstimate out;
  out.x = (1.0 - beta) * a.x + beta * b.x;
  const AlongVector da = a.x - out.x, db = b.x - out.x;
  out.P = (1.0 - beta) * (a.P + da * da.transpose()) + beta * (b.P + db * db.transpose());
  return out;
}

Track toCartesian(const RoadMap& map, int lane, const AlongEstimate& e, double lateral_variance) {
  const LanePose pose = map.pointAt(lane, e.x(0));
  const Eigen::Vector2d t = pose.tangent;
  const Eigen::Vector2d n(-t.y(), t.x());
  Eigen::Matrix<double, 6, 3> G = Eigen::Matrix<double, 6, 3>::Zero();
  for (int k = 0; k < 3; ++k) {
    G(kPosX + k, k) = t.x();
    G(kPosY + k, k) = t.y();
  }
  Track track;
  track.x = G * e.x;
  track.x(kPosX) = pose.position.x();
  track.x(kPosY) = pose.position.y();
  track.P = G * e.P * G.transpose();
  const double v = e.x(1), a = e.x(2);
  const double across[3] = {
      lateral_variance, kHeadingSigma * kHeadingSigma * (v * v + e.P(1, 1)) + 0.01,
      kCrossAccelerationSigma * kCrossAccelerationSigma + kHeadingSigma * kHeadingSigma * a * a};
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) track.P(3 * r + k, 3 * c + k) += across[k] * n(r) * n(c);
  return track;
}

Track mixtureOf(const Track* tracks, const double* weights, int n) {
  Track out;
  double total = 0;
  out.x.setZero();
  for (int i = 0; i < n; ++i) {
    out.x += weights[i] * tracks[i].x;
    total += weights[i];
  }
  out.x /= total;
  out.P.setZero();
  for (int i = 0; i < n; ++i) {
    const TargetVector d = tracks[i].x - out.x;
    out.P += weights[i] / total * (tracks[i].P + d * d.transpose());
  }
  out.P = 0.5 * (out.P + out.P.transpose()).eval();
  return out;
}

}  // namespace standoff::tracking
