#include "report/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quadevo::report {

namespace {

double mean_of(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return x.empty() ? 0.0 : s / static_cast<double>(x.size());
}

std::vector<double> centred(const std::vector<double>& x) {
  const double m = mean_of(x);
  std::vector<double> d(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) d[i] = x[i] - m;
  return d;
}

// Normalized cross-correlation of a[k] with b[k + lag] over their overlap.
double correlation_at(const std::vector<double>& a, const std::vector<double>& b, long lag) {
  const long n = static_cast<long>(std::min(a.size(), b.size()));
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (long k = std::max(0L, -lag); k < n && k + lag < n; ++k) {
    const double x = a[static_cast<std::size_t>(k)], y = b[static_cast<std::size_t>(k + lag)];
    ab += x * y;
    aa += x * x;
    bb += y * y;
  }
  if (aa <= 0.0 || bb <= 0.0) return 0.0;
  return ab / std::sqrt(aa * bb);
}

// Offset in (-0.5, 0.5) of the vertex of the parabola through (-1, l), (0, c), (1, r).
double parabola_vertex(double l, double c, double r) {
  const double den = l - 2.0 * c + r;
  if (!(std::fabs(den) > 1e-15)) return 0.0;
  const double d = 0.5 * (l - r) / den;
  return std::clamp(d, -0.5, 0.5);
}

bool is_constant(const std::vector<double>& d) {
  double aa = 0.0;
  for (double v : d) aa += v * v;
  return !(aa > 1e-24 * static_cast<double>(d.size()));
}

}  // namespace

std::optional<double> dominant_period(const std::vector<double>& x, double dt, double min_correlation) {
  const std::vector<double> d = centred(x);
  const long n = static_cast<long>(d.size());
  if (n < 8 || is_constant(d) || !(dt > 0.0)) return std::nullopt;
  const long max_lag = n / 2;
  // Unbiased autocorrelation, normalized by the variance.
  double var = 0.0;
  for (double v : d) var += v * v;
  var /= static_cast<double>(n);
  std::vector<double> r(static_cast<std::size_t>(max_lag + 2), 0.0);
  for (long lag = 0; lag <= max_lag + 1 && lag < n; ++lag) {
    double s = 0.0;
    for (long k = 0; k + lag < n; ++k) s += d[static_cast<std::size_t>(k)] * d[static_cast<std::size_t>(k + lag)];
    r[static_cast<std::size_t>(lag)] = s / static_cast<double>(n - lag) / var;
  }
  long first_negative = -1;
  for (long lag = 1; lag <= max_lag; ++lag) {
    if (r[static_cast<std::size_t>(lag)] < 0.0) {
      first_negative = lag;
      break;
    }
  }
  if (first_negative < 0) return std::nullopt;
  double best = -std::numeric_limits<double>::infinity();
  for (long lag = first_negative; lag <= max_lag; ++lag) best = std::max(best, r[static_cast<std::size_t>(lag)]);
  if (!(best >= min_correlation)) return std::nullopt;
  // The first local maximum that comes near the highest one (not a harmonic's multiple).
  for (long lag = first_negative; lag <= max_lag; ++lag) {
    const double c = r[static_cast<std::size_t>(lag)];
    const double l = r[static_cast<std::size_t>(lag - 1)];
    const double rr = r[static_cast<std::size_t>(lag + 1)];
    if (c >= l && c >= rr && c >= 0.8 * best) {
      return (static_cast<double>(lag) + parabola_vertex(l, c, rr)) * dt;
    }
  }
  return std::nullopt;
}

std::optional<Phase> relative_phase(const std::vector<double>& reference, const std::vector<double>& signal, double dt,
                                    double period) {
  if (!(dt > 0.0) || !(period > 0.0)) return std::nullopt;
  const std::vector<double> a = centred(reference), b = centred(signal);
  const double p = period / dt;  // samples per period
  const long n = static_cast<long>(std::min(a.size(), b.size()));
  if (static_cast<double>(n) < p + 2.0 || is_constant(a) || is_constant(b)) return std::nullopt;
  const long lags = static_cast<long>(std::ceil(p));
  long best_lag = 0;
  double best = -std::numeric_limits<double>::infinity();
  for (long lag = 0; lag < lags; ++lag) {
    const double c = correlation_at(a, b, lag);
    if (c > best) {
      best = c;
      best_lag = lag;
    }
  }
  const double delta = parabola_vertex(correlation_at(a, b, best_lag - 1), best, correlation_at(a, b, best_lag + 1));
  double cycles = std::fmod((static_cast<double>(best_lag) + delta) / p, 1.0);
  if (cycles < 0.0) cycles += 1.0;
  if (cycles >= 1.0) cycles = 0.0;
  Phase out;
  out.cycles = cycles;
  out.lag_seconds = cycles * period;
  out.correlation = best;
  return out;
}

std::vector<Peak> section_maxima(const std::vector<double>& x, double dt, double hysteresis) {
  std::vector<Peak> peaks;
  const std::size_t n = x.size();
  if (n < 3) return peaks;
  const double m = mean_of(x);
  double var = 0.0;
  for (double v : x) var += (v - m) * (v - m);
  const double sd = std::sqrt(var / static_cast<double>(n));
  if (!(sd > 0.0)) return peaks;
  const double hi = m + hysteresis * sd, lo = m - hysteresis * sd;
  // A signal that starts above `hi` is inside an excursion whose start is
  // unknown: that one does not count (armed once it falls below `lo`).
  bool armed = !(x[0] > hi), above = false;
  Peak cur;
  for (std::size_t k = 0; k < n; ++k) {
    const double v = x[k];
    if (above) {
      if (v > cur.value) {
        cur.value = v;
        cur.index = static_cast<int>(k);
      }
      if (v < lo) {
        cur.t = cur.index * dt;
        peaks.push_back(cur);
        above = false;
      }
    } else if (v < lo) {
      armed = true;
    } else if (armed && v > hi) {
      above = true;
      cur.value = v;
      cur.index = static_cast<int>(k);
    }
  }
  return peaks;  // an excursion still open at the end is dropped
}

std::optional<ReturnMapFit> fit_return_map(const std::vector<Peak>& peaks) {
  if (peaks.size() < 3) return std::nullopt;
  ReturnMapFit f;
  f.pairs = static_cast<int>(peaks.size()) - 1;
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k + 1 < peaks.size(); ++k) {
    const double x = peaks[k].value, y = peaks[k + 1].value;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double np = f.pairs;
  const double den = np * sxx - sx * sx;
  if (std::fabs(den) > 1e-18 * std::max(1.0, np * sxx)) {
    f.slope = (np * sxy - sx * sy) / den;
    f.intercept = (sy - f.slope * sx) / np;
  } else {  // all maxima equal: a single fixed point
    f.slope = 0.0;
    f.intercept = sy / np;
  }
  f.fixed_point = std::fabs(1.0 - f.slope) > 1e-12 ? f.intercept / (1.0 - f.slope) : std::nan("");
  double s = 0.0;
  for (const Peak& p : peaks) s += p.value;
  f.mean = s / static_cast<double>(peaks.size());
  double v = 0.0;
  for (const Peak& p : peaks) v += (p.value - f.mean) * (p.value - f.mean);
  f.spread = std::sqrt(v / static_cast<double>(peaks.size()));
  return f;
}

}  // namespace quadevo::report
