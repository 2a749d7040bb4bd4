// Dryden turbulence: the scales of MIL-F-8785C's low-altitude model, and the generated gusts'
// variance, correlation and power spectra against the model's.
#include "guidance/dryden.h"

#include <cmath>
#include <complex>
#include <vector>

#include <gtest/gtest.h>
#include <unsupported/Eigen/FFT>

namespace standoff::guidance {
namespace {

constexpr double kAirspeed = 40.0;

TEST(DrydenTest, ScalesFollowTheLowAltitudeFormulas) {
  // 150 m = 492.1 ft: 0.177 + 0.000823 h = 0.58202; L = h / 0.58202^1.2 = 942.2 ft = 287.2 m;
  // moderate: W20 = 30 kt = 15.43 m/s, sigma_w = 1.543 m/s, sigma_u = sigma_w / 0.58202^0.4
  // = 1.916 m/s.
  const DrydenScales s = drydenScales(Turbulence::Moderate, 150.0);
  const double base = 0.177 + 0.000823 * (150.0 / 0.3048);
  EXPECT_NEAR(s.length_u, 150.0 / std::pow(base, 1.2), 1e-9);
  EXPECT_NEAR(s.length_u, 287.2, 0.1);
  EXPECT_EQ(s.length_u, s.length_v);
  EXPECT_NEAR(s.sigma_u, 0.1 * 30.0 * 0.514444 / std::pow(base, 0.4), 1e-9);
  EXPECT_NEAR(s.sigma_u, 1.916, 0.001);
  EXPECT_EQ(s.sigma_u, s.sigma_v);
}

TEST(DrydenTest, IntensityScalesWithTheSeverityAndVanishesInCalm) {
  const DrydenScales light = drydenScales(Turbulence::Light, 150.0);
  const DrydenScales moderate = drydenScales(Turbulence::Moderate, 150.0);
  const DrydenScales severe = drydenScales(Turbulence::Severe, 150.0);
  EXPECT_NEAR(moderate.sigma_u / light.sigma_u, 2.0, 1e-12);
  EXPECT_NEAR(severe.sigma_u / light.sigma_u, 3.0, 1e-12);
  EXPECT_EQ(drydenScales(Turbulence::None, 150.0).sigma_u, 0.0);
  DrydenGust calm(drydenScales(Turbulence::None, 150.0), kAirspeed, 0.5, 7);
  for (int i = 0; i < 10; ++i) calm.advance();
  EXPECT_EQ(calm.gust(), Eigen::Vector2d::Zero());
}

TEST(DrydenTest, AltitudeIsClampedToTheLowAltitudeModel) {
  const DrydenScales top = drydenScales(Turbulence::Light, kDrydenMaxAltitudeM);
  const DrydenScales above = drydenScales(Turbulence::Light, 2000.0);
  EXPECT_EQ(top.length_u, above.length_u);
  EXPECT_EQ(top.sigma_u, above.sigma_u);
  // At 1000 ft sigma_u reaches sigma_w (the low-altitude model meets the high-altitude one).
  EXPECT_NEAR(top.sigma_u, 0.1 * 15.0 * 0.514444, 1e-9);
  EXPECT_NEAR(top.length_u, kDrydenMaxAltitudeM, 1e-9);  // L = h at 1000 ft
}

TEST(DrydenTest, EachPsdIntegratesToItsVariance) {
  const DrydenScales s = drydenScales(Turbulence::Severe, 100.0);
  // Trapezoid on a log grid from 1e-6 to 1e4 rad/s.
  double iu = 0, iv = 0;
  const int n = 200000;
  const double lo = std::log(1e-6), hi = std::log(1e4);
  for (int i = 0; i < n; ++i) {
    const double w0 = std::exp(lo + (hi - lo) * i / n), w1 = std::exp(lo + (hi - lo) * (i + 1) / n);
    iu += 0.5 * (drydenPsdU(w0, s, kAirspeed) + drydenPsdU(w1, s, kAirspeed)) * (w1 - w0);
    iv += 0.5 * (drydenPsdV(w0, s, kAirspeed) + drydenPsdV(w1, s, kAirspeed)) * (w1 - w0);
  }
  EXPECT_NEAR(iu / (s.sigma_u * s.sigma_u), 1.0, 1e-3);
  EXPECT_NEAR(iv / (s.sigma_v * s.sigma_v), 1.0, 1e-3);
}

// One-sided PSD, (m/s)^2 per rad/s, of the point samples of a process with PSD `psd` taken
// every dt: the continuous PSD folded at the Nyquist frequency (sampling aliases, it does not
// filter).
template <class Psd>
double sampledPsd(double omega, double dt, Psd psd) {
  const double period = 2.0 * M_PI / dt;
  double sum = psd(omega);
  for (int k = 1; k <= 2000; ++k) sum += psd(k * period - omega) + psd(k * period + omega);
  return sum;
}

struct Spectra {
  std::vector<double> omega, u, v;  // Welch estimates, one-sided, per rad/s
  double var_u = 0, var_v = 0, lag1_u = 0;
};

// Welch's method: Hann-windowed segments of `segment` samples, half overlapping.
Spectra welch(DrydenGust& gust, double dt, int segments, int segment) {
  const int total = segment / 2 * (segments + 1);
  std::vector<double> u(total), v(total);
  for (int i = 0; i < total; ++i) {
    u[i] = gust.gust().x();
    v[i] = gust.gust().y();
    gust.advance();
  }
  Spectra out;
  double lag = 0;
  for (int i = 0; i < total; ++i) {
    out.var_u += u[i] * u[i] / total;
    out.var_v += v[i] * v[i] / total;
    if (i + 1 < total) lag += u[i] * u[i + 1] / (total - 1);
  }
  out.lag1_u = lag / out.var_u;
  std::vector<double> window(segment);
  double window_power = 0;
  for (int i = 0; i < segment; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2.0 * M_PI * i / segment);
    window_power += window[i] * window[i];
  }
  const int bins = segment / 2;
  out.omega.resize(bins);
  out.u.assign(bins, 0.0);
  out.v.assign(bins, 0.0);
  Eigen::FFT<double> fft;
  std::vector<double> piece(segment);
  std::vector<std::complex<double>> spectrum;
  for (int s = 0; s < segments; ++s) {
    for (int pass = 0; pass < 2; ++pass) {
      const std::vector<double>& x = pass == 0 ? u : v;
      for (int i = 0; i < segment; ++i) piece[i] = window[i] * x[s * segment / 2 + i];
      fft.fwd(spectrum, piece);
      std::vector<double>& acc = pass == 0 ? out.u : out.v;
      // One-sided, per rad/s: 2 dt |X|^2 / (sum w^2) per Hz, divided by 2 pi.
      for (int k = 1; k < bins; ++k)
        acc[k] += dt * std::norm(spectrum[k]) / (M_PI * window_power) / segments;
    }
  }
  for (int k = 0; k < bins; ++k) out.omega[k] = 2.0 * M_PI * k / (segment * dt);
  return out;
}

TEST(DrydenTest, GeneratedGustsHaveDrydensVarianceCorrelationAndSpectra) {
  const double dt = 0.5;  // the default control period
  const DrydenScales s = drydenScales(Turbulence::Moderate, 150.0);
  DrydenGust gust(s, kAirspeed, dt, 2026);
  const Spectra est = welch(gust, dt, 600, 1024);

  // Variance and the u component's one-step correlation exp(-V dt / L).
  EXPECT_NEAR(est.var_u / (s.sigma_u * s.sigma_u), 1.0, 0.05);
  EXPECT_NEAR(est.var_v / (s.sigma_v * s.sigma_v), 1.0, 0.05);
  EXPECT_NEAR(est.lag1_u, std::exp(-kAirspeed * dt / s.length_u), 0.01);

  // The spectra, averaged over octave bands from 0.03 rad/s to the Nyquist frequency (2 pi):
  // within 10 % in every band (Welch's estimate over 600 segments has ~2-4 % scatter per band;
  // the Hann window's leakage is below 2 % at these corner frequencies).
  const auto psd_u = [&](double w) { return drydenPsdU(w, s, kAirspeed); };
  const auto psd_v = [&](double w) { return drydenPsdV(w, s, kAirspeed); };
  int bands = 0;
  for (double lo = 0.03; lo * 2.0 <= M_PI / dt; lo *= 2.0) {
    double eu = 0, ev = 0, ru = 0, rv = 0;
    int n = 0;
    for (size_t k = 1; k < est.omega.size(); ++k) {
      if (est.omega[k] < lo || est.omega[k] >= 2.0 * lo) continue;
      eu += est.u[k];
      ev += est.v[k];
      ru += sampledPsd(est.omega[k], dt, psd_u);
      rv += sampledPsd(est.omega[k], dt, psd_v);
      ++n;
    }
    ASSERT_GT(n, 0);
    EXPECT_NEAR(eu / ru, 1.0, 0.10) << "u band from " << lo << " rad/s";
    EXPECT_NEAR(ev / rv, 1.0, 0.10) << "v band from " << lo << " rad/s";
    ++bands;
  }
  EXPECT_GE(bands, 6);
}

TEST(DrydenTest, TheStreamDependsOnTheSeedOnly) {
  const DrydenScales s = drydenScales(Turbulence::Light, 150.0);
  DrydenGust a(s, kAirspeed, 0.5, 11), b(s, kAirspeed, 0.5, 11), c(s, kAirspeed, 0.5, 12);
  for (int i = 0; i < 50; ++i) {
    a.advance();
    b.advance();
    c.advance();
  }
  EXPECT_EQ(a.gust(), b.gust());
  EXPECT_NE(a.gust(), c.gust());
}

}  // namespace
}  // namespace standoff::guidance
