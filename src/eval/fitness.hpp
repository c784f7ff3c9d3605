#pragma once
// Fitness, paper eqs. (9)-(11), as a pure function of what an episode
// recorded (docs/model.md#episode-and-fitness):
//   tilt      beta-bar    = mean over samples of |pitch| + |roll|        (deg)
//   remaining upsilon-bar = Upsilon - mean forward speed                 (cm/s)
//   f = alpha1 * tilt + alpha2 * remaining                               (lower is better)
// A fallen episode adds fall_penalty * (1 + (1 - t_fall / T)); a diverged one
// scores diverged_fitness.
#include <string>
#include <vector>

#include "eval/episode.hpp"
#include "eval/world.hpp"

namespace quadevo {

// What the fitness needs from one episode. The episode loop fills it without
// allocating (vectors reserved once per runner).
struct EpisodeRecord {
  double control_dt = 0.01;        // s per sample
  double episode_seconds = 10.0;   // T, the planned length (s)
  std::vector<double> pitch;       // rad at each sample t_k = k * control_dt, k < samples
  std::vector<double> roll;        // rad, same samples
  double forward_start = 0.0;      // m, body x at t = 0
  double forward_end = 0.0;        // m, body x after the last sample ran
  double lateral_start = 0.0;      // m, body y at t = 0
  double lateral_end = 0.0;        // m, body y after the last sample ran
  bool fell = false;
  bool diverged = false;

  int samples() const { return static_cast<int>(pitch.size()); }
  void clear() {
    pitch.clear();
    roll.clear();
    forward_start = forward_end = lateral_start = lateral_end = 0.0;
    fell = diverged = false;
  }
};

// Largest |mean forward speed| (cm/s) the remaining term uses. Physical gaits
// stay far below it; it bounds every non-fallen score below fall_penalty.
double speed_clamp(const FitnessParams& params);

// Eqs. 9-11 plus the fall and divergence rules. Pure; fills every field of
// EpisodeResult (samples, sim_seconds = samples * control_dt).
EpisodeResult score_episode(const EpisodeRecord& record, const FitnessParams& params);

// The largest tilt (in the params' reading) an episode that did not fall can score.
double max_kept_tilt(const FitnessParams& params, double fall_tilt_deg);

// Empty when the parameters guarantee that every fallen episode scores above
// every non-fallen one for tilt thresholds up to `fall_tilt_deg`; otherwise
// the reason.
std::string check_fitness_params(const FitnessParams& params, double fall_tilt_deg);

// ---- scoring several courses by the crossings (adapt.score = "crossed") -----
// How far past the start of a course's last segment the torso must end for
// the course to count as crossed (m): the hind feet, 0.15 m behind the
// torso, are then 0.35 m onto that ground, over the last kink. The same rule
// as scripts/adapt_compare.py's tables.
constexpr double kCrossedBeyond = 0.5;

// The episode crossed `course` (a course of at least two segments): it did
// not fall or diverge, and its forward distance reached the last segment's
// start + kCrossedBeyond.
bool crossed_course(const TerrainSpec& course, const EpisodeResult& episode);

// What each course not crossed adds to the score: more than the spread of
// any two episode scores (kept or fallen), so that fewer courses not crossed
// always rank first and the mean orders the rest.
double uncrossed_penalty(const FitnessParams& params, double fall_tilt_deg);

// The largest score a non-diverged result over `courses` courses can reach
// under "crossed" (the diverged score must stay above it).
double crossed_score_ceiling(const FitnessParams& params, double fall_tilt_deg, std::size_t courses);

}  // namespace quadevo
