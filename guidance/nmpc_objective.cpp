#include "guidance/nmpc_objective.h"

#include <algorithm>
#include <cmath>

namespace standoff::guidance {

namespace {

// Guards the unit vectors of the phase and collision terms against a zero distance.
constexpr double kMinDistance = 1e-9;

double signOf(double a) { return a >= 0.0 ? 1.0 : -1.0; }  // eq. 56: sgn(0) = +1

// Accumulates one weighted residual 1/2 w rho^2 with gradient d rho / dp = grad_rho.
struct PositionAccumulator {
  Eigen::Vector2d* gradient;
  Eigen::Matrix2d* curvature;
  double cost = 0.0;
  void add(double weight, double rho, const Eigen::Vector2d& grad_rho) {
    cost += 0.5 * weight * rho * rho;
    if (gradient) *gradient += (weight * rho) * grad_rho;
    if (curvature) *curvature += weight * grad_rho * grad_rho.transpose();
  }
};

}  // namespace

NmpcObjective::NmpcObjective(const NmpcOptions& options)
    : options_(options),
      model_(PredictionModel::fromOptions(options)),
      horizon_(options.horizon),
      trajectory_(5, options.horizon + 1),
      costate_(5, options.horizon + 1),
      sensitivity_(5, 2 * options.horizon),
      heading_cos_sin_(2, options.horizon) {}

void NmpcObjective::cachePartnerRotations(const NmpcProblem& problem) {
  const size_t n = std::min<size_t>(problem.partners.size(), kCachedPartners);
  for (size_t p = 0; p < n; ++p) {
    const double phi = problem.partners[p].desired_phase_offset;
    partner_rotation_[p] = Eigen::Vector2d(std::cos(phi), std::sin(phi));
  }
}

Eigen::Vector2d NmpcObjective::partnerRotation(const NmpcProblem& problem, size_t index) const {
  if (index < kCachedPartners) return partner_rotation_[index];
  const double phi = problem.partners[index].desired_phase_offset;
  return Eigen::Vector2d(std::cos(phi), std::sin(phi));
}

void NmpcObjective::rollout(const NmpcProblem& problem, const ControlSequence& controls) {
  trajectory_.col(0) = problem.x0;
  Eigen::Vector2d gust = problem.gust;
  for (int k = 0; k < horizon_; ++k) {
    const Eigen::Vector2d drift = model_.ts * (problem.wind + gust);
    gust *= problem.gust_decay;
    // The same step as PredictionModel::step, keeping cos/sin psi_k for the derivatives.
    const auto x = trajectory_.col(k);
    const double c = std::cos(x(kPsi)), s = std::sin(x(kPsi));
    heading_cos_sin_(0, k) = c;
    heading_cos_sin_(1, k) = s;
    auto next = trajectory_.col(k + 1);
    next(kX) = x(kX) + model_.ts * x(kV) * c + drift.x();
    next(kY) = x(kY) + model_.ts * x(kV) * s + drift.y();
    next(kPsi) = x(kPsi) + model_.ts * x(kOmega);
    next(kV) = model_.a_v * x(kV) + (1.0 - model_.a_v) * controls(0, k);
    next(kOmega) = model_.a_w * x(kOmega) + (1.0 - model_.a_w) * controls(1, k);
  }
}

double NmpcObjective::positionTerms(const NmpcProblem& problem, int k, Eigen::Vector2d* gradient,
                                    Eigen::Matrix2d* curvature) const {
  const bool terminal = k == horizon_;
  const double w_r = terminal ? options_.pr : options_.qr;
  const double w_d = (terminal ? options_.pd : options_.qd) * problem.phase_weight_scale;
  const double rd2 = options_.rd * options_.rd;
  PositionAccumulator acc{gradient, curvature};

  const Eigen::Vector2d p = trajectory_.col(k).head<2>();
  const Eigen::Vector2d target = problem.target_positions.col(k);
  const Eigen::Vector2d r = p - target;
  const double r_norm = std::max(r.norm(), kMinDistance);

  // Standoff (eq. 28): r~ = (rd^2 - |r|^2) / rd^2, squared in the cost (eq. 27 corrected).
  acc.add(w_r, (rd2 - r.squaredNorm()) / rd2, (-2.0 / rd2) * r);

  for (size_t index = 0; index < problem.partners.size(); ++index) {
    const PartnerPrediction& partner = problem.partners[index];
    const Eigen::Vector2d pp = partner.positions.col(k);
    if (partner.keep_phase) {
      // Generalised eq. 29: d~ = (|r||rp| - r^T R(-phi) rp) / rd^2 >= 0, zero when
      // theta_p - theta = phi; for phi = pi this is exactly (r^T rp + |r||rp|) / rd^2.
      const Eigen::Vector2d rp = pp - target;
      const Eigen::Vector2d rotation = partnerRotation(problem, index);
      const double c = rotation(0), s = rotation(1);
      const Eigen::Vector2d rotated(c * rp.x() + s * rp.y(), -s * rp.x() + c * rp.y());
      const double rp_norm = rp.norm();
      if (options_.phase_term == PhaseTerm::Paper) {
        const double d = (r_norm * rp_norm - r.dot(rotated)) / rd2;
        acc.add(w_d, d, ((rp_norm / r_norm) * r - rotated) / rd2);
      } else {
        // 1 - cos(gap - phi) = 1 - r^T w / (|r||w|), |w| = |rp|.
        const double inv = 1.0 / (r_norm * std::max(rp_norm, kMinDistance));
        const double cosine = r.dot(rotated) * inv;
        acc.add(w_d, 1.0 - cosine, (cosine / (r_norm * r_norm)) * r - inv * rotated);
      }
    }
    if (!terminal) {
      // Collision (eq. 37): Sc = (rc - |p - pp|) / rc, penalised only when positive (eq. 39).
      const Eigen::Vector2d separation = p - pp;
      const double distance = std::max(separation.norm(), kMinDistance);
      const double sc = (options_.rc - distance) / options_.rc;
      if (sc > 0.0) acc.add(options_.mu_c, sc, separation * (-1.0 / (distance * options_.rc)));
    }
  }
  return acc.cost;
}

double NmpcObjective::terminalTerms(const NmpcProblem& problem,
                                    Eigen::Matrix<double, 5, 1>* gradient,
                                    Eigen::Matrix<double, 5, 5>* curvature) const {
  if (options_.terminal_cost == TerminalCost::None) return 0.0;
  // Residual rho = h - t (2-vector), h = (cos psi, sin psi), t = the CCW unit tangent
  // (-r_y, r_x) / |r|: 1/2 pt |rho|^2 = pt (1 - cos(psi - theta - pi/2)).
  const auto x = trajectory_.col(horizon_);
  const Eigen::Vector2d r = x.head<2>() - problem.target_positions.col(horizon_);
  const double r_norm = std::max(r.norm(), kMinDistance);
  const Eigen::Vector2d radial = r / r_norm;
  const Eigen::Vector2d tangent(-radial.y(), radial.x());
  const Eigen::Vector2d heading(std::cos(x(kPsi)), std::sin(x(kPsi)));
  const Eigen::Vector2d heading_rate(-heading.y(), heading.x());  // d h / d psi
  // d rho / d x (2 x 5): d t / d p = R90 (I - radial radial^T) / |r|.
  Eigen::Matrix<double, 2, 5> jacobian = Eigen::Matrix<double, 2, 5>::Zero();
  const Eigen::Matrix2d projector =
      (Eigen::Matrix2d::Identity() - radial * radial.transpose()) / r_norm;
  Eigen::Matrix2d rotate90;
  rotate90 << 0.0, -1.0, 1.0, 0.0;
  jacobian.leftCols<2>() = -rotate90 * projector;
  Eigen::Vector2d rho;
  // The wind expected over the last step of the horizon.
  const Eigen::Vector2d wind =
      problem.wind + std::pow(problem.gust_decay, horizon_ - 1) * problem.gust;
  if (wind.isZero(0.0)) {
    // Still air: the course is the heading.
    rho = heading - tangent;
    jacobian.col(kPsi) = heading_rate;
  } else {
    // In wind the aircraft crabs: what must follow the orbit is its course over the ground,
    // g = (v h + w) / |v h + w|, not its heading (up to asin(w / v) apart). dg/da = (I - g g^T)
    // / |a| with a = v h + w, da/dpsi = v dh/dpsi, da/dv = h.
    const Eigen::Vector2d ground = x(kV) * heading + wind;
    const double speed = std::max(ground.norm(), kMinDistance);
    const Eigen::Vector2d course = ground / speed;
    const Eigen::Matrix2d normalise =
        (Eigen::Matrix2d::Identity() - course * course.transpose()) / speed;
    rho = course - tangent;
    jacobian.col(kPsi) = normalise * (x(kV) * heading_rate);
    jacobian.col(kV) = normalise * heading;
  }
  const double w = options_.pt;
  if (gradient) gradient->noalias() += w * jacobian.transpose() * rho;
  if (curvature) curvature->noalias() += w * jacobian.transpose() * jacobian;
  return 0.5 * w * rho.squaredNorm();
}

double NmpcObjective::controlTerms(const Control& u, Eigen::Vector2d* gradient,
                                   Eigen::Vector2d* curvature) const {
  double cost = 0.0;
  auto add = [&](int channel, double weight, double rho, double drho) {
    cost += 0.5 * weight * rho * rho;
    if (gradient) (*gradient)(channel) += weight * rho * drho;
    if (curvature) (*curvature)(channel) += weight * drho * drho;
  };
  const double dv = u(0) - options_.v0;
  add(0, options_.rv, dv / options_.vmax, 1.0 / options_.vmax);
  add(1, options_.rw, (u(1) - options_.v0 / options_.rd) / options_.wmax, 1.0 / options_.wmax);
  // Input-limit penalties (eqs. 35-36), with the 1/vmax, 1/wmax and sgn(u_w) of the correction.
  const double sv = (std::abs(dv) - options_.vmax) / options_.vmax;
  if (sv > 0.0) add(0, options_.mu_v, sv, signOf(dv) / options_.vmax);
  const double sw = (std::abs(u(1)) - options_.wmax) / options_.wmax;
  if (sw > 0.0) add(1, options_.mu_w, sw, signOf(u(1)) / options_.wmax);
  return cost;
}

double NmpcObjective::cost(const NmpcProblem& problem, const ControlSequence& controls) {
  cachePartnerRotations(problem);
  rollout(problem, controls);
  double total = 0.0;
  for (int k = 0; k <= horizon_; ++k) total += positionTerms(problem, k, nullptr, nullptr);
  for (int k = 0; k < horizon_; ++k) total += controlTerms(controls.col(k), nullptr, nullptr);
  if (options_.terminal_cost != TerminalCost::None)
    total += terminalTerms(problem, nullptr, nullptr);
  return total;
}

double NmpcObjective::costAndGradient(const NmpcProblem& problem, const ControlSequence& controls,
                                      ControlSequence& gradient) {
  cachePartnerRotations(problem);
  rollout(problem, controls);
  const double ts = model_.ts;
  double total = 0.0;
  // lambda_N = d phi / d x_N; lambda_k = dL_k/dx_k + A_k^T lambda_{k+1}.
  for (int k = horizon_; k >= 0; --k) {
    Eigen::Vector2d dpos = Eigen::Vector2d::Zero();
    total += positionTerms(problem, k, &dpos, nullptr);
    Eigen::Matrix<double, 5, 1> lambda = Eigen::Matrix<double, 5, 1>::Zero();
    lambda.head<2>() = dpos;
    if (k == horizon_ && options_.terminal_cost != TerminalCost::None) {
      total += terminalTerms(problem, &lambda, nullptr);
    }
    if (k < horizon_) {
      const auto next = costate_.col(k + 1);
      const double c = heading_cos_sin_(0, k), s = heading_cos_sin_(1, k);
      const double v = trajectory_(kV, k);
      lambda(kX) += next(kX);
      lambda(kY) += next(kY);
      lambda(kPsi) += ts * v * (-s * next(kX) + c * next(kY)) + next(kPsi);
      lambda(kV) += ts * (c * next(kX) + s * next(kY)) + model_.a_v * next(kV);
      lambda(kOmega) += ts * next(kPsi) + model_.a_w * next(kOmega);
      // g_k = dL_k/du_k + B^T lambda_{k+1} (eq. 54 corrected; B from eq. 55 corrected).
      Eigen::Vector2d du = Eigen::Vector2d::Zero();
      total += controlTerms(controls.col(k), &du, nullptr);
      du(0) += (1.0 - model_.a_v) * next(kV);
      du(1) += (1.0 - model_.a_w) * next(kOmega);
      gradient.col(k) = du;
    }
    costate_.col(k) = lambda;
  }
  return total;
}

double NmpcObjective::gaussNewton(const NmpcProblem& problem, const ControlSequence& controls,
                                  Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) {
  cachePartnerRotations(problem);
  rollout(problem, controls);
  const double ts = model_.ts;
  const int n = 2 * horizon_;
  gradient.setZero();
  hessian.setZero();
  sensitivity_.setZero();
  double total = positionTerms(problem, 0, nullptr, nullptr);  // independent of U

  for (int k = 0; k < horizon_; ++k) {
    // Control terms of u_k: diagonal curvature.
    Eigen::Vector2d du = Eigen::Vector2d::Zero();
    Eigen::Vector2d ddu = Eigen::Vector2d::Zero();
    total += controlTerms(controls.col(k), &du, &ddu);
    gradient.segment<2>(2 * k) += du;
    hessian(2 * k, 2 * k) += ddu(0);
    hessian(2 * k + 1, 2 * k + 1) += ddu(1);

    // S_{k+1} = A_k S_k + B E_k, in place: each row reads only rows updated after it.
    const int used = 2 * k;  // columns of S_k that can be non-zero
    const double v = trajectory_(kV, k);
    const double c = heading_cos_sin_(0, k), s = heading_cos_sin_(1, k);
    for (int j = 0; j < used; ++j) {
      const double s_psi = sensitivity_(kPsi, j), s_v = sensitivity_(kV, j);
      sensitivity_(kX, j) += ts * (-v * s * s_psi + c * s_v);
      sensitivity_(kY, j) += ts * (v * c * s_psi + s * s_v);
      sensitivity_(kPsi, j) += ts * sensitivity_(kOmega, j);
      sensitivity_(kV, j) *= model_.a_v;
      sensitivity_(kOmega, j) *= model_.a_w;
    }
    sensitivity_(kV, 2 * k) = 1.0 - model_.a_v;
    sensitivity_(kOmega, 2 * k + 1) = 1.0 - model_.a_w;

    // Position terms at k+1: H += G^T M G, g += G^T m with G = d(x, y)_{k+1} / dU.
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    Eigen::Matrix2d curvature = Eigen::Matrix2d::Zero();
    total += positionTerms(problem, k + 1, &m, &curvature);
    // Position k+1 depends on u_0..u_{k-1} only (Euler: the lag enters one step later).
    for (int i = 0; i < used; ++i) {
      const double gx = sensitivity_(kX, i), gy = sensitivity_(kY, i);
      gradient(i) += gx * m(0) + gy * m(1);
      const double tx = curvature(0, 0) * gx + curvature(0, 1) * gy;
      const double ty = curvature(1, 0) * gx + curvature(1, 1) * gy;
      for (int j = 0; j <= i; ++j) {
        hessian(i, j) += tx * sensitivity_(kX, j) + ty * sensitivity_(kY, j);
      }
    }
  }
  if (options_.terminal_cost != TerminalCost::None) {
    // sensitivity_ now holds dx_N/dU: the terminal term over the whole state.
    Eigen::Matrix<double, 5, 1> g5 = Eigen::Matrix<double, 5, 1>::Zero();
    Eigen::Matrix<double, 5, 5> w5 = Eigen::Matrix<double, 5, 5>::Zero();
    total += terminalTerms(problem, &g5, &w5);
    for (int i = 0; i < n; ++i) {
      gradient(i) += sensitivity_.col(i).dot(g5);
      const Eigen::Matrix<double, 5, 1> wi = w5 * sensitivity_.col(i);
      for (int j = 0; j <= i; ++j) hessian(i, j) += sensitivity_.col(j).dot(wi);
    }
  }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) hessian(i, j) = hessian(j, i);
  return total;
}

double NmpcObjective::stageModel(const NmpcProblem& problem, const ControlSequence& controls,
                                 StageModel& stages) {
  cachePartnerRotations(problem);
  rollout(problem, controls);
  double total = positionTerms(problem, 0, nullptr, nullptr);  // independent of U
  stages.position_gradient.col(0).setZero();
  stages.position_curvature.col(0).setZero();
  for (int k = 0; k < horizon_; ++k) {
    Eigen::Vector2d du = Eigen::Vector2d::Zero();
    Eigen::Vector2d ddu = Eigen::Vector2d::Zero();
    total += controlTerms(controls.col(k), &du, &ddu);
    stages.control_gradient.col(k) = du;
    stages.control_curvature.col(k) = ddu;
    stages.linearisation.col(k) << trajectory_(kV, k), heading_cos_sin_(0, k),
        heading_cos_sin_(1, k);

    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    Eigen::Matrix2d curvature = Eigen::Matrix2d::Zero();
    total += positionTerms(problem, k + 1, &m, &curvature);
    stages.position_gradient.col(k + 1) = m;
    stages.position_curvature.col(k + 1) = Eigen::Map<const Eigen::Vector4d>(curvature.data());
  }
  stages.terminal_gradient.setZero();
  stages.terminal_curvature.setZero();
  if (options_.terminal_cost != TerminalCost::None) {
    total += terminalTerms(problem, &stages.terminal_gradient, &stages.terminal_curvature);
  }
  return total;
}

}  // namespace standoff::guidance
