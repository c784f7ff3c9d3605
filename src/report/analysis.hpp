#pragma once
// Signal analysis for the report's figures (docs/report.md): the period and
// relative phase of leg signals (Fig. 7, by cross-correlation), and the
// Poincaré section of the body tilt (Fig. 11). Pure functions of sampled
// signals x[k] at t = k * dt.
#include <optional>
#include <vector>

namespace quadevo::report {

// The dominant period of x (s): the lag of the highest autocorrelation peak
// after the autocorrelation first turns negative, refined by a parabola
// through the peak. Empty when x does not oscillate: constant, fewer than two
// periods long, or a peak correlation below `min_correlation`.
std::optional<double> dominant_period(const std::vector<double>& x, double dt, double min_correlation = 0.3);

struct Phase {
  double lag_seconds = 0.0;  // s, in [0, period): `signal` lags `reference` by this much
  double cycles = 0.0;       // lag / period, in [0, 1)
  double correlation = 0.0;  // normalized cross-correlation at that lag, in [-1, 1]
};

// The phase of `signal` relative to `reference`, both sampled at dt, for an
// oscillation of `period` s: the lag L in [0, period) that maximizes the
// normalized cross-correlation of reference(t) with signal(t + L), refined by
// a parabola. So signal(t) ~ reference(t - cycles * period). Empty when a
// signal is constant or shorter than one period.
std::optional<Phase> relative_phase(const std::vector<double>& reference, const std::vector<double>& signal, double dt,
                                    double period);

struct Peak {
  int index = 0;     // sample index of the maximum
  double t = 0.0;    // s
  double value = 0.0;
};

// The Poincaré section of Fig. 11: one maximum per excursion of x above its
// mean. With m the mean and s the standard deviation of x, an excursion
// starts when x rises above m + h and ends when it falls below m - h, with
// h = hysteresis * s (a Schmitt trigger, so noise does not split an
// excursion); its largest sample is the section point. Excursions cut by the
// start (the signal starts above m + h) or by the end (it has not fallen back
// below m - h) are dropped. Empty for a constant signal.
std::vector<Peak> section_maxima(const std::vector<double>& x, double dt, double hysteresis = 0.25);

// Least-squares line through the Poincaré pairs (p_k, p_k+1):
// p_k+1 = slope * p_k + intercept. |slope| < 1 means successive maxima are
// drawn to the fixed point p* = intercept / (1 - slope).
struct ReturnMapFit {
  int pairs = 0;
  double slope = 0.0, intercept = 0.0;
  double fixed_point = 0.0;      // NaN when slope is 1
  double mean = 0.0, spread = 0.0;  // mean and standard deviation of the maxima
};
std::optional<ReturnMapFit> fit_return_map(const std::vector<Peak>& peaks);

}  // namespace quadevo::report
