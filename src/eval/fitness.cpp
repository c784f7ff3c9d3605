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

  // Eq. 9: the tilt over the samples that ran, in the configured reading.
  double tilt_sum = 0.0;
  const auto pitch = [&](int k) { return rec.pitch[static_cast<std::size_t>(k)]; };
  const auto roll = [&](int k) { return rec.roll[static_cast<std::size_t>(k)]; };
  if (p.tilt == TiltReading::kAngle) {
    for (int k = 0; k < n; ++k) tilt_sum += std::fabs(pitch(k)) + std::fabs(roll(k));
    r.tilt = n > 0 ? kDegPerRad * tilt_sum / n : 0.0;
  } else if (p.tilt == TiltReading::kOscillation) {
    double mp = 0.0, mr = 0.0;
    for (int k = 0; k < n; ++k) mp += pitch(k), mr += roll(k);
    if (n > 0) mp /= n, mr /= n;
    for (int k = 0; k < n; ++k) tilt_sum += std::fabs(pitch(k) - mp) + std::fabs(roll(k) - mr);
    r.tilt = n > 0 ? kDegPerRad * tilt_sum / n : 0.0;
  } else {
    for (int k = 1; k < n; ++k) tilt_sum += std::fabs(pitch(k) - pitch(k - 1)) + std::fabs(roll(k) - roll(k - 1));
    r.tilt = n > 1 ? std::min(kMaxTiltRate, kDegPerRad * tilt_sum / ((n - 1) * rec.control_dt)) : 0.0;
  }

  // Eq. 10: the mean of d(ell)/dt over the run is the net displacement over
  // the elapsed time; m/s -> cm/s, clamped (see speed_clamp). `distance` is
  // the forward one in either reading.
  r.distance = rec.forward_end - rec.forward_start;
  const double ell = p.distance == DistanceReading::kResultant
                         ? std::hypot(r.distance, rec.lateral_end - rec.lateral_start)
                         : r.distance;
  const double speed = r.sim_seconds > 0.0 ? 100.0 * ell / r.sim_seconds : 0.0;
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

double max_kept_tilt(const FitnessParams& p, double fall_tilt_deg) {
  // An upright episode keeps |pitch| and |roll| under fall_tilt_deg, so each
  // deviates from its mean by under twice that; the rate is capped.
  if (p.tilt == TiltReading::kAngle) return 2.0 * fall_tilt_deg;
  if (p.tilt == TiltReading::kOscillation) return 4.0 * fall_tilt_deg;
  return kMaxTiltRate;
}

std::string check_fitness_params(const FitnessParams& p, double fall_tilt_deg) {
  // Worst non-fallen score: alpha1 * 2 * fall_tilt + alpha2 * (Upsilon + vmax);
  // best fallen score:      alpha2 * (Upsilon - vmax) + fall_penalty.
  const double vmax = speed_clamp(p);
  const double worst_kept = p.alpha1 * max_kept_tilt(p, fall_tilt_deg) + (std::isfinite(vmax) ? p.alpha2 * 2.0 * vmax : 0.0);
  if (!(worst_kept < p.fall_penalty)) {
    return "fall_penalty above the worst kept score's spread 2*alpha1*fall_tilt_deg*2 + 2*alpha2*speed_clamp = " +
           format_double(worst_kept) + ", so every fallen gait ranks below every kept one (docs/model.md), got " +
           format_double(p.fall_penalty);
  }
  if (!(p.diverged_fitness > p.alpha1 * max_kept_tilt(p, fall_tilt_deg) + p.alpha2 * (std::fabs(p.upsilon) + vmax) + 2.0 * p.fall_penalty)) {
    return "diverged_fitness above every fallen score (docs/model.md), got " + format_double(p.diverged_fitness);
  }
  return "";
}

bool crossed_course(const TerrainSpec& course, const EpisodeResult& episode) {
  if (course.course.size() < 2 || episode.fell || episode.diverged) return false;
  const int last = static_cast<int>(course.course.size()) - 1;
  return episode.distance >= course_segment_start(course, last) + kCrossedBeyond;
}

double uncrossed_penalty(const FitnessParams& p, double fall_tilt_deg) {
  // Scores lie in [alpha2 * (Upsilon - vmax), alpha1 * max_kept_tilt +
  // alpha2 * (Upsilon + vmax) + 2 * fall_penalty]; one more fall_penalty
  // makes the penalty strictly larger than that width.
  const double vmax = speed_clamp(p);
  const double speed_width = std::isfinite(vmax) ? p.alpha2 * 2.0 * vmax : 0.0;
  return p.alpha1 * max_kept_tilt(p, fall_tilt_deg) + speed_width + 3.0 * p.fall_penalty;
}

double crossed_score_ceiling(const FitnessParams& p, double fall_tilt_deg, std::size_t courses) {
  const double vmax = speed_clamp(p);
  const double worst_fallen = p.alpha1 * max_kept_tilt(p, fall_tilt_deg) +
                              (std::isfinite(vmax) ? p.alpha2 * (std::fabs(p.upsilon) + vmax) : 0.0) + 2.0 * p.fall_penalty;
  return worst_fallen + static_cast<double>(courses) * uncrossed_penalty(p, fall_tilt_deg);
}

}  // namespace quadevo
