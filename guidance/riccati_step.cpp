#include "guidance/riccati_step.h"

namespace standoff::guidance {

namespace {

using Matrix5d = Eigen::Matrix<double, 5, 5>;
using Vector5d = Eigen::Matrix<double, 5, 1>;
using Gain = Eigen::Matrix<double, 2, 5>;

// A_k = I except for the kinematics' dependence on psi and v and the lags: seven entries, so
// products with A_k are written out instead of multiplying dense 5x5 matrices.
struct StageJacobian {
  double x_psi, x_v, y_psi, y_v;  // d(x, y)_{k+1} / d(psi, v)_k
  double psi_omega;               // ts
  double v_v, omega_omega;        // lag retentions a_v, a_w

  StageJacobian(const PredictionModel& model, const StageModel& stages, int k) {
    const double v = stages.linearisation(0, k);
    const double c = stages.linearisation(1, k), s = stages.linearisation(2, k);
    x_psi = -model.ts * v * s;
    x_v = model.ts * c;
    y_psi = model.ts * v * c;
    y_v = model.ts * s;
    psi_omega = model.ts;
    v_v = model.a_v;
    omega_omega = model.a_w;
  }

  // A^T p (column j of A combines the rows of p).
  EIGEN_ALWAYS_INLINE Vector5d transposeTimes(const Vector5d& p) const {
    Vector5d out;
    out(kX) = p(kX);
    out(kY) = p(kY);
    out(kPsi) = x_psi * p(kX) + y_psi * p(kY) + p(kPsi);
    out(kV) = x_v * p(kX) + y_v * p(kY) + v_v * p(kV);
    out(kOmega) = psi_omega * p(kPsi) + omega_omega * p(kOmega);
    return out;
  }
  // A dx (without the input).
  EIGEN_ALWAYS_INLINE Vector5d times(const Vector5d& dx) const {
    Vector5d out;
    out(kX) = dx(kX) + x_psi * dx(kPsi) + x_v * dx(kV);
    out(kY) = dx(kY) + y_psi * dx(kPsi) + y_v * dx(kV);
    out(kPsi) = dx(kPsi) + psi_omega * dx(kOmega);
    out(kV) = v_v * dx(kV);
    out(kOmega) = omega_omega * dx(kOmega);
    return out;
  }
  // P <- A^T P A for a symmetric P, leaving P A (before the update) in `pa`: its rows v and
  // omega are B^T P A. Only the lower triangle of A^T P A is formed (the columns of A that are
  // not unit vectors combine at most three rows), then mirrored.
  EIGEN_ALWAYS_INLINE void congruence(Matrix5d& p, Matrix5d& pa) const {
    pa.col(kX) = p.col(kX);
    pa.col(kY) = p.col(kY);
    pa.col(kPsi) = x_psi * p.col(kX) + y_psi * p.col(kY) + p.col(kPsi);
    pa.col(kV) = x_v * p.col(kX) + y_v * p.col(kY) + v_v * p.col(kV);
    pa.col(kOmega) = psi_omega * p.col(kPsi) + omega_omega * p.col(kOmega);
    for (int j = 0; j < 5; ++j) {
      p(kX, j) = pa(kX, j);
      p(kY, j) = pa(kY, j);
    }
    for (int j = 0; j <= kPsi; ++j) {
      p(kPsi, j) = x_psi * pa(kX, j) + y_psi * pa(kY, j) + pa(kPsi, j);
    }
    for (int j = 0; j <= kV; ++j) p(kV, j) = x_v * pa(kX, j) + y_v * pa(kY, j) + v_v * pa(kV, j);
    for (int j = 0; j <= kOmega; ++j) {
      p(kOmega, j) = psi_omega * pa(kPsi, j) + omega_omega * pa(kOmega, j);
    }
    mirrorLower(p);
  }

  static EIGEN_ALWAYS_INLINE void mirrorLower(Matrix5d& p) {
    for (int j = 1; j < 5; ++j) {
      for (int i = 0; i < j; ++i) p(i, j) = p(j, i);
    }
  }
};

// Adds the position terms' curvature / gradient of stage k to a state-space matrix / vector.
void addPositionCurvature(const StageModel& stages, int k, Matrix5d& p) {
  p.topLeftCorner<2, 2>() += stages.curvature(k);
}
void addPositionGradient(const StageModel& stages, int k, Vector5d& p) {
  p.head<2>() += stages.position_gradient.col(k);
}

}  // namespace

RiccatiStep::RiccatiStep(const PredictionModel& model, int horizon)
    : model_(model),
      horizon_(horizon),
      gradient_(2, horizon),
      hessian_diagonal_(2, horizon),
      feedforward_(2, horizon),
      gains_(10, horizon) {}

void RiccatiStep::linearise(const StageModel& stages) {
  const double bv = 1.0 - model_.a_v, bw = 1.0 - model_.a_w;  // B = [bv e_v, bw e_omega]
  // Costate lambda_k = q_k + A_k^T lambda_{k+1}; g_k = r_k + B^T lambda_{k+1}. The Hessian's
  // diagonal comes from L_k = Q_k + A_k^T L_{k+1} A_k (the curvature of the future positions
  // seen from x_k): H_kk = R_k + diag(B^T L_{k+1} B).
  Vector5d lambda = stages.terminal_gradient;
  addPositionGradient(stages, horizon_, lambda);
  Matrix5d future = stages.terminal_curvature;
  Matrix5d scratch;
  addPositionCurvature(stages, horizon_, future);
  for (int k = horizon_ - 1; k >= 0; --k) {
    gradient_(0, k) = stages.control_gradient(0, k) + bv * lambda(kV);
    gradient_(1, k) = stages.control_gradient(1, k) + bw * lambda(kOmega);
    hessian_diagonal_(0, k) = stages.control_curvature(0, k) + bv * bv * future(kV, kV);
    hessian_diagonal_(1, k) = stages.control_curvature(1, k) + bw * bw * future(kOmega, kOmega);
    if (k == 0) break;
    const StageJacobian a(model_, stages, k);
    lambda = a.transposeTimes(lambda);
    addPositionGradient(stages, k, lambda);
    a.congruence(future, scratch);
    addPositionCurvature(stages, k, future);
  }
}

void RiccatiStep::solve(const StageModel& stages, const ControlSequence& damping,
                        const HeldMask& held, ControlSequence& step) {
  const double bv = 1.0 - model_.a_v, bw = 1.0 - model_.a_w;
  // Cost-to-go V_k(dx) = 1/2 dx^T P dx + p^T dx of the LQ model, from the last stage back.
  Matrix5d P = stages.terminal_curvature;
  Vector5d p = stages.terminal_gradient;
  addPositionCurvature(stages, horizon_, P);
  addPositionGradient(stages, horizon_, p);
  for (int k = horizon_ - 1; k >= 0; --k) {
    const StageJacobian a(model_, stages, k);
    // B^T P B, read before P becomes A^T P A.
    const double p_vv = P(kV, kV), p_vw = P(kV, kOmega), p_ww = P(kOmega, kOmega);
    Matrix5d PA;
    a.congruence(P, PA);
    Gain Qux;  // B^T P A
    Qux.row(0) = bv * PA.row(kV);
    Qux.row(1) = bw * PA.row(kOmega);
    Eigen::Matrix2d Quu;  // R + B^T P B + damping
    Quu << stages.control_curvature(0, k) + bv * bv * p_vv + damping(0, k), bv * bw * p_vw,
        bv * bw * p_vw, stages.control_curvature(1, k) + bw * bw * p_ww + damping(1, k);
    // qu = r_k + B^T p, with the gradient of stage k's own control terms.
    const Eigen::Vector2d qu(stages.control_gradient(0, k) + bv * p(kV),
                             stages.control_gradient(1, k) + bw * p(kOmega));

    // The minimiser over the free channels of u_k; a held channel keeps du = 0 (the dense LM's
    // identity row), so it drops out of the 2x2 system.
    Gain K = Gain::Zero();
    Eigen::Vector2d d = Eigen::Vector2d::Zero();
    const bool free_v = !held(0, k), free_w = !held(1, k);
    if (free_v && free_w) {
      const double det = Quu(0, 0) * Quu(1, 1) - Quu(0, 1) * Quu(1, 0);
      Eigen::Matrix2d inverse;
      inverse << Quu(1, 1), -Quu(0, 1), -Quu(1, 0), Quu(0, 0);
      inverse /= det;
      K.noalias() = -inverse * Qux;
      d.noalias() = -inverse * qu;
    } else if (free_v || free_w) {
      const int c = free_v ? 0 : 1;
      K.row(c) = -Qux.row(c) / Quu(c, c);
      d(c) = -qu(c) / Quu(c, c);
    }
    Eigen::Map<Gain>(gains_.col(k).data()) = K;
    feedforward_.col(k) = d;
    if (k == 0) break;  // x_0 is fixed: its cost-to-go is never needed

    // P_k = Q_k + A^T P A + Qux^T K, p_k = q_k + A^T p + Qux^T d (the free channels' optimum).
    // Qux^T K = -Qux^T Quu^-1 Qux is symmetric: its lower triangle, mirrored.
    for (int j = 0; j < 5; ++j) {
      for (int i = j; i < 5; ++i) P(i, j) += Qux(0, i) * K(0, j) + Qux(1, i) * K(1, j);
    }
    StageJacobian::mirrorLower(P);
    addPositionCurvature(stages, k, P);
    p = a.transposeTimes(p);
    p.noalias() += Qux.transpose() * d;
    addPositionGradient(stages, k, p);
  }

  Vector5d dx = Vector5d::Zero();
  for (int k = 0; k < horizon_; ++k) {
    const Eigen::Vector2d du =
        Eigen::Map<const Gain>(gains_.col(k).data()) * dx + feedforward_.col(k);
    step.col(k) = du;
    const StageJacobian a(model_, stages, k);
    dx = a.times(dx);
    dx(kV) += bv * du(0);
    dx(kOmega) += bw * du(1);
  }
}

double RiccatiStep::predictedDecrease(const StageModel& stages, const ControlSequence& step) const {
  const double bv = 1.0 - model_.a_v, bw = 1.0 - model_.a_w;
  double model_change = 0.0;  // g^T s + 1/2 s^T H s, with H s split over the stages
  Vector5d dx = Vector5d::Zero();
  for (int k = 0; k < horizon_; ++k) {
    const Eigen::Vector2d s = step.col(k);
    model_change += gradient_.col(k).dot(s) +
                    0.5 * (stages.control_curvature.col(k).array() * s.array().square()).sum();
    const StageJacobian a(model_, stages, k);
    dx = a.times(dx);
    dx(kV) += bv * s(0);
    dx(kOmega) += bw * s(1);
    const Eigen::Vector2d dp = dx.head<2>();
    model_change += 0.5 * dp.dot(stages.curvature(k + 1) * dp);
  }
  model_change += 0.5 * dx.dot(stages.terminal_curvature * dx);  // dx is dx_N here
  return -model_change;
}

}  // namespace standoff::guidance
