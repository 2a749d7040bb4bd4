#pragma once
// The Gauss-Newton model of the NMPC objective stage by stage, before NmpcObjective::gaussNewton
// condenses it into the dense H = G^T M G: each position residual depends on x_k alone, each
// control residual on u_k alone, and x_{k+1} = f(x_k, u_k). A structured solver (riccati_step.h)
// works on this form in O(N). Sized once for the horizon.
#include <Eigen/Core>

namespace standoff::guidance {

struct StageModel {
  explicit StageModel(int horizon)
      : position_gradient(2, horizon + 1),
        position_curvature(4, horizon + 1),
        control_gradient(2, horizon),
        control_curvature(2, horizon),
        linearisation(3, horizon),
        terminal_gradient(Eigen::Matrix<double, 5, 1>::Zero()),
        terminal_curvature(Eigen::Matrix<double, 5, 5>::Zero()) {}

  // O(1), no allocation: the buffers trade places.
  void swap(StageModel& other) {
    position_gradient.swap(other.position_gradient);
    position_curvature.swap(other.position_curvature);
    control_gradient.swap(other.control_gradient);
    control_curvature.swap(other.control_curvature);
    linearisation.swap(other.linearisation);
    terminal_gradient.swap(other.terminal_gradient);
    terminal_curvature.swap(other.terminal_curvature);
  }

  int horizon() const { return static_cast<int>(control_gradient.cols()); }
  Eigen::Map<const Eigen::Matrix2d> curvature(int k) const {
    return Eigen::Map<const Eigen::Matrix2d>(position_curvature.col(k).data());
  }

  // Column k = 1..N: gradient and Gauss-Newton curvature (2x2, column-major) of the position
  // terms at x_k with respect to (x_k, y_k). Column 0 is zero: x_0 does not depend on U.
  Eigen::Matrix<double, 2, Eigen::Dynamic> position_gradient;
  Eigen::Matrix<double, 4, Eigen::Dynamic> position_curvature;
  // Column k < N: gradient and diagonal Gauss-Newton curvature of the control terms of u_k.
  Eigen::Matrix<double, 2, Eigen::Dynamic> control_gradient;
  Eigen::Matrix<double, 2, Eigen::Dynamic> control_curvature;
  // Column k < N: (v_k, cos psi_k, sin psi_k), all the dynamics' Jacobian A_k depends on.
  Eigen::Matrix<double, 3, Eigen::Dynamic> linearisation;
  // The terminal cost-to-go (NmpcOptions::terminal_cost) at x_N, over the whole state: gradient
  // and Gauss-Newton curvature; zero without one.
  Eigen::Matrix<double, 5, 1> terminal_gradient;
  Eigen::Matrix<double, 5, 5> terminal_curvature;
};

}  // namespace standoff::guidance
