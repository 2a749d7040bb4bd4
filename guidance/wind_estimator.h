#pragma once
// What one aircraft knows of the wind: the difference between its velocity over the ground
// (satellite navigation) and its air velocity (airspeed along the heading). Its latest sample is
// the wind now; smoothed, the gusts average out and the mean wind remains. The smoother is the
// steady-state Kalman filter of a slowly wandering wind seen through white gust noise: an
// exponential average with time constant tau. The guidance laws predict and compensate with this
// knowledge (WindKnowledge), never with the true wind.
#include <cmath>

#include <Eigen/Core>

namespace standoff::guidance {

// The wind as a law uses it: the mean, and the gust of now (wind now minus the mean), which
// decays towards the mean as Dryden's gusts lose their correlation (by gust_decay per control
// step: exp(-Ts V / L), V the airspeed and L the scale length of the aircraft's altitude).
struct WindKnowledge {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Vector2d gust = Eigen::Vector2d::Zero();
  double gust_decay = 0.0;  // in [0, 1): 0 = the gust is forgotten after this step

  Eigen::Vector2d now() const { return mean + gust; }
  // The expected wind k control steps ahead (k = 0: now).
  Eigen::Vector2d ahead(int k) const { return mean + std::pow(gust_decay, k) * gust; }
};

class WindEstimator {
 public:
  // period_s: the update period; time_constant_s: the averaging time (> 0).
  WindEstimator(double period_s, double time_constant_s);

  // One sample of the wind triangle; the first sample is taken as the estimate.
  void update(const Eigen::Vector2d& ground_velocity, const Eigen::Vector2d& air_velocity);
  const Eigen::Vector2d& estimate() const { return estimate_; }  // the mean wind
  const Eigen::Vector2d& latest() const { return latest_; }      // the wind now
  // The mean and the gust of now, with the given per-step gust decay.
  WindKnowledge knowledge(double gust_decay) const {
    return {estimate_, latest_ - estimate_, gust_decay};
  }

 private:
  double gain_;
  bool started_ = false;
  Eigen::Vector2d estimate_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d latest_ = Eigen::Vector2d::Zero();
};

}  // namespace standoff::guidance
