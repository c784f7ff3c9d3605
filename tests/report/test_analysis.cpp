// The signal analysis behind Figs. 7 and 11, on synthetic signals with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "report/analysis.hpp"

namespace quadevo::report {
namespace {

constexpr double kDt = 0.01;

std::vector<double> wave(double seconds, double hz, double phase_cycles, double (*shape)(double)) {
  std::vector<double> x;
  for (int k = 0; k * kDt < seconds; ++k) x.push_back(shape(2.0 * M_PI * (hz * k * kDt - phase_cycles)));
  return x;
}

double sine(double a) { return std::sin(a); }
// A Matsuoka-like output: a rectified, skewed oscillation.
double relu_skewed(double a) { return std::max(0.0, std::sin(a) + 0.4 * std::sin(2.0 * a + 0.5)); }

TEST(Period, SineAndSkewedWave) {
  for (double hz : {0.8, 1.7, 3.1}) {
    const auto p = dominant_period(wave(8.0, hz, 0.0, sine), kDt);
    ASSERT_TRUE(p.has_value()) << hz;
    EXPECT_NEAR(*p, 1.0 / hz, 0.01 / hz) << hz;
    const auto q = dominant_period(wave(8.0, hz, 0.1, relu_skewed), kDt);
    ASSERT_TRUE(q.has_value()) << hz;
    EXPECT_NEAR(*q, 1.0 / hz, 0.01 / hz) << hz;
  }
}

TEST(Period, NoneForConstantOrTooShort) {
  EXPECT_FALSE(dominant_period(std::vector<double>(500, 0.3), kDt).has_value());
  EXPECT_FALSE(dominant_period(wave(0.8, 1.0, 0.0, sine), kDt).has_value());  // less than 2 periods
  std::vector<double> ramp;
  for (int k = 0; k < 500; ++k) ramp.push_back(k * 0.01);
  EXPECT_FALSE(dominant_period(ramp, kDt).has_value());
}

TEST(Phase, KnownShiftsOfSines) {
  const double hz = 1.6;
  const auto ref = wave(6.0, hz, 0.0, sine);
  for (double shift : {0.0, 0.1, 0.25, 0.5, 0.75, 0.93}) {
    const auto ph = relative_phase(ref, wave(6.0, hz, shift, sine), kDt, 1.0 / hz);
    ASSERT_TRUE(ph.has_value()) << shift;
    double err = std::fabs(ph->cycles - shift);
    err = std::min(err, 1.0 - err);  // 0.999 and 0.0 are the same phase
    EXPECT_LT(err, 0.005) << shift << " got " << ph->cycles;
    EXPECT_NEAR(ph->lag_seconds, ph->cycles / hz, 1e-12);
    EXPECT_GT(ph->correlation, 0.99);
  }
}

TEST(Phase, KnownShiftsOfRectifiedWaves) {
  const double hz = 2.2;
  const auto ref = wave(6.0, hz, 0.0, relu_skewed);
  for (double shift : {0.25, 0.5, 0.6}) {
    const auto ph = relative_phase(ref, wave(6.0, hz, shift, relu_skewed), kDt, 1.0 / hz);
    ASSERT_TRUE(ph.has_value());
    EXPECT_NEAR(ph->cycles, shift, 0.01);
  }
}

TEST(Phase, NoiseAndOffsetDoNotMatter) {
  const double hz = 1.3;
  Rng rng(11);
  auto ref = wave(8.0, hz, 0.0, sine);
  auto sig = wave(8.0, hz, 0.3, sine);
  for (double& v : sig) v = 2.5 * v + 7.0 + rng.uniform(-0.2, 0.2);
  const auto ph = relative_phase(ref, sig, kDt, 1.0 / hz);
  ASSERT_TRUE(ph.has_value());
  EXPECT_NEAR(ph->cycles, 0.3, 0.01);
}

TEST(Phase, NoneForConstantSignal) {
  EXPECT_FALSE(relative_phase(wave(4.0, 1.0, 0.0, sine), std::vector<double>(400, 1.0), kDt, 1.0).has_value());
}

TEST(Poincare, OneMaximumPerExcursionWithKnownValues) {
  // Cycle c of a 1 Hz wave has amplitude 1 + 0.1 c; its peak is at t = c + 0.25 s.
  std::vector<double> x;
  for (int k = 0; k < 800; ++k) {
    const double t = k * kDt;
    const int c = static_cast<int>(t);
    x.push_back((1.0 + 0.1 * c) * std::sin(2.0 * M_PI * t));
  }
  const auto peaks = section_maxima(x, kDt);
  ASSERT_EQ(peaks.size(), 8u);
  for (std::size_t c = 0; c < peaks.size(); ++c) {
    EXPECT_NEAR(peaks[c].value, 1.0 + 0.1 * static_cast<double>(c), 1e-9) << c;
    EXPECT_NEAR(peaks[c].t, static_cast<double>(c) + 0.25, 1e-9) << c;
    EXPECT_EQ(peaks[c].index, static_cast<int>(std::lround(peaks[c].t / kDt)));
  }
}

TEST(Poincare, NoiseDoesNotSplitAnExcursion) {
  Rng rng(2);
  std::vector<double> x;
  for (int k = 0; k < 1000; ++k) x.push_back(std::sin(2.0 * M_PI * 1.25 * k * kDt) + rng.uniform(-0.05, 0.05));
  const auto peaks = section_maxima(x, kDt);
  EXPECT_EQ(peaks.size(), 12u);  // 12.5 cycles; the one cut by the end is dropped
  for (const Peak& p : peaks) EXPECT_NEAR(p.value, 1.0, 0.06);
}

TEST(Poincare, ExcursionsCutByTheEdgesAreDropped) {
  // Starts at a peak (cos), ends in the middle of one: only the 3 whole ones count.
  std::vector<double> x;
  for (int k = 0; k <= 340; ++k) x.push_back(std::cos(2.0 * M_PI * k * kDt));
  const auto peaks = section_maxima(x, kDt);
  ASSERT_EQ(peaks.size(), 3u);
  EXPECT_NEAR(peaks[0].t, 1.0, 1e-9);
  EXPECT_NEAR(peaks[2].t, 3.0, 1e-9);
  EXPECT_TRUE(section_maxima(std::vector<double>(100, 0.5), kDt).empty());
}

TEST(Poincare, ReturnMapFitFindsTheFixedPoint) {
  // p_k+1 = 0.5 p_k + 1 converges to 2.
  std::vector<Peak> peaks;
  double p = 5.0;
  for (int k = 0; k < 8; ++k) {
    peaks.push_back(Peak{k, static_cast<double>(k), p});
    p = 0.5 * p + 1.0;
  }
  const auto fit = fit_return_map(peaks);
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->pairs, 7);
  EXPECT_NEAR(fit->slope, 0.5, 1e-12);
  EXPECT_NEAR(fit->intercept, 1.0, 1e-12);
  EXPECT_NEAR(fit->fixed_point, 2.0, 1e-12);
  EXPECT_FALSE(fit_return_map({peaks[0], peaks[1]}).has_value());
}

}  // namespace
}  // namespace quadevo::report
