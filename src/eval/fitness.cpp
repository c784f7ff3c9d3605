#include "eval/fitness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/files.hpp"

namespace quadevo {

namespace {
constexpr double kDegPerRad = 180.0 / M_PI;
}

double speed_clamp(const FitnessParams& p) {
  return p.alpha2 > 0.0 ? p.fall_penalty / (4.0 * p.alpha2) : std::numeric_limits<double>::infinity();
}

EpisodeResult score_episode(const EpisodeRecord& rec, const FitnessParams& p) {
  EpisodeResult r;
  const int n = rec.samples();
  r.samples = n;
  r.sim_seconds = n * rec.control_dt;
  r.fell = rec.fell;
  r.diverged = rec.diverged;

  // Eq. 9: mean tilt over the samples that ran, in degrees.
  double tilt_sum = 0.0;
  for (int k = 0; k < n; ++k) {
    tilt_sum += std::fabs(rec.pitch[static_cast<std::size_t>(k)]) + std::fabs(rec.roll[static_cast<std::size_t>(k)]);
  }
  r.tilt = n > 0 ? kDegPerRad * tilt_sum / n : 0.0;

  // Eq. 10: the mean of d(ell)/dt over the run is the net forward displacement
  // over the elapsed time; m/s -> cm/s, clamped (see speed_clamp).
  r.distance = rec.forward_end - rec.forward_start;
  const double speed = r.sim_seconds > 0.0 ? 100.0 * r.distance / r.sim_seconds : 0.0;
  const double vmax = speed_clamp(p);
  r.remaining = p.upsilon - std::clamp(speed, -vmax, vmax);

  // Eq. 11.
  r.fitness = p.alpha1 * r.tilt + p.alpha2 * r.remaining;
  if (rec.fell) {
    const double t_fall = std::min(r.sim_seconds, rec.episode_seconds);
    r.fitness += p.fall_penalty * (1.0 + (1.0 - t_fall / rec.episode_seconds));
  }
  if (rec.diverged || !std::isfinite(r.fitness)) {
    r.diverged = true;
    r.fitness = p.diverged_fitness;
  }
  return r;
}

std::string check_fitness_params(const FitnessParams& p, double fall_tilt_deg) {
  // Worst non-fallen score: alpha1 * 2 * fall_tilt + alpha2 * (Upsilon + vmax);
  // best fallen score:      alpha2 * (Upsilon - vmax) + fall_penalty.
  const double vmax = speed_clamp(p);
  const double worst_kept = p.alpha1 * 2.0 * fall_tilt_deg + (std::isfinite(vmax) ? p.alpha2 * 2.0 * vmax : 0.0);
  if (!(worst_kept < p.fall_penalty)) {
    return "fall_penalty above the worst kept score's spread 2*alpha1*fall_tilt_deg*2 + 2*alpha2*speed_clamp = " +
           format_double(worst_kept) + ", so every fallen gait ranks below every kept one (docs/model.md), got " +
           format_double(p.fall_penalty);
  }
  if (!(p.diverged_fitness > p.alpha1 * 2.0 * fall_tilt_deg + p.alpha2 * (std::fabs(p.upsilon) + vmax) + 2.0 * p.fall_penalty)) {
    return "diverged_fitness above every fallen score (docs/model.md), got " + format_double(p.diverged_fitness);
  }
  return "";
}

}  // namespace quadevo
