#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "eval/fitness.hpp"

using namespace quadevo;

namespace {

EpisodeRecord synthetic(int samples, double dt, double pitch_rad, double roll_rad, double distance) {
  EpisodeRecord r;
  r.control_dt = dt;
  r.episode_seconds = 10.0;
  r.pitch.assign(static_cast<std::size_t>(samples), pitch_rad);
  r.roll.assign(static_cast<std::size_t>(samples), roll_rad);
  r.forward_start = 1.5;
  r.forward_end = 1.5 + distance;
  return r;
}

}  // namespace

TEST(Fitness, KnownAnswer) {
  // 4 samples of 0.5 s; |pitch| + |roll| = 0.1, 0.15, 0.05, 0 rad.
  EpisodeRecord r;
  r.control_dt = 0.5;
  r.episode_seconds = 2.0;
  r.pitch = {0.1, -0.1, 0.0, 0.0};
  r.roll = {0.0, 0.05, -0.05, 0.0};
  r.forward_start = -0.2;
  r.forward_end = 0.2;  // 0.4 m in 2 s = 20 cm/s
  const FitnessParams p;  // alpha 0.75 / 0.25, Upsilon 50 cm/s
  const EpisodeResult e = score_episode(r, p);
  const double tilt = 0.075 * 180.0 / M_PI;  // 4.2972 deg
  EXPECT_NEAR(e.tilt, tilt, 1e-12);
  EXPECT_NEAR(e.remaining, 30.0, 1e-12);
  EXPECT_NEAR(e.distance, 0.4, 1e-15);
  EXPECT_NEAR(e.fitness, 0.75 * tilt + 0.25 * 30.0, 1e-12);  // 10.7229
  EXPECT_EQ(e.samples, 4);
  EXPECT_DOUBLE_EQ(e.sim_seconds, 2.0);
  EXPECT_FALSE(e.fell);
  EXPECT_FALSE(e.diverged);
}

TEST(Fitness, BackwardsIsWorseThanStandingIsWorseThanWalking) {
  const FitnessParams p;
  const double walk = score_episode(synthetic(1000, 0.01, 0.02, 0.01, 2.0), p).fitness;
  const double stand = score_episode(synthetic(1000, 0.01, 0.02, 0.01, 0.0), p).fitness;
  const double back = score_episode(synthetic(1000, 0.01, 0.02, 0.01, -1.0), p).fitness;
  EXPECT_LT(walk, stand);
  EXPECT_LT(stand, back);
  EXPECT_NEAR(stand - walk, 0.25 * 20.0, 1e-9);  // 2 m in 10 s = 20 cm/s
  // More tilt is worse at equal speed.
  EXPECT_LT(walk, score_episode(synthetic(1000, 0.01, 0.2, 0.01, 2.0), p).fitness);
}

TEST(Fitness, FallAddsThePenaltyAndLongerSurvivalIsBetter) {
  const FitnessParams p;
  EpisodeRecord r = synthetic(500, 0.01, 0.1, 0.0, 0.5);
  r.fell = true;
  const EpisodeResult e = score_episode(r, p);
  EXPECT_TRUE(e.fell);
  const double base = 0.75 * (0.1 * 180 / M_PI) + 0.25 * (50.0 - 10.0);  // 0.5 m in 5 s
  EXPECT_NEAR(e.fitness, base + 1000.0 * (1.0 + 0.5), 1e-9);
  EpisodeRecord later = synthetic(900, 0.01, 0.1, 0.0, 0.9);
  later.fell = true;
  EXPECT_LT(score_episode(later, p).fitness, e.fitness);
}

TEST(Fitness, EveryFallenGaitRanksBelowEveryKeptOne) {
  const FitnessParams p;
  const double tilt_limit = 60.0 * M_PI / 180.0;  // EpisodeSettings::fall_tilt_deg
  ASSERT_EQ(check_fitness_params(p, 60.0), "");
  // Worst kept: maximal tilt on both axes, running backwards absurdly fast.
  const EpisodeResult worst_kept = score_episode(synthetic(1000, 0.01, tilt_limit, tilt_limit, -1e6), p);
  // Best fallen: no tilt, forward absurdly fast, falling on the very last sample.
  EpisodeRecord best_fallen = synthetic(1000, 0.01, 0.0, 0.0, 1e6);
  best_fallen.fell = true;
  const EpisodeResult bf = score_episode(best_fallen, p);
  EXPECT_LT(worst_kept.fitness, bf.fitness);
  EXPECT_LT(worst_kept.fitness, p.fall_penalty);
  // The speed term is clamped at fall_penalty / (4 alpha2) = 1000 cm/s.
  EXPECT_DOUBLE_EQ(speed_clamp(p), 1000.0);
  EXPECT_DOUBLE_EQ(worst_kept.remaining, 50.0 + 1000.0);
  EXPECT_DOUBLE_EQ(bf.remaining, 50.0 - 1000.0);
  EXPECT_DOUBLE_EQ(worst_kept.distance, -1e6);  // reported unclamped
  // A too small penalty is refused.
  FitnessParams weak = p;
  weak.fall_penalty = 150.0;
  EXPECT_NE(check_fitness_params(weak, 60.0), "");
}

TEST(Fitness, DivergedScoresTheWorst) {
  const FitnessParams p;
  EpisodeRecord r = synthetic(20, 0.01, 0.0, 0.0, 0.0);
  r.diverged = true;
  const EpisodeResult e = score_episode(r, p);
  EXPECT_TRUE(e.diverged);
  EXPECT_EQ(e.fitness, p.diverged_fitness);
  EXPECT_EQ(e.samples, 20);
  // A non-finite record is treated as diverged too.
  EpisodeRecord nan = synthetic(20, 0.01, std::nan(""), 0.0, 0.0);
  EXPECT_TRUE(score_episode(nan, p).diverged);
  EXPECT_EQ(score_episode(nan, p).fitness, p.diverged_fitness);
}

TEST(Fitness, EmptyRecordIsFinite) {
  EpisodeRecord r;
  const EpisodeResult e = score_episode(r, FitnessParams{});
  EXPECT_EQ(e.samples, 0);
  EXPECT_DOUBLE_EQ(e.tilt, 0.0);
  EXPECT_DOUBLE_EQ(e.remaining, 50.0);
}

// The three readings of eq. 9 and the two of eq. 10, on known answers.
TEST(Fitness, TiltReadingsKnownAnswers) {
  EpisodeRecord r;
  r.control_dt = 0.5;
  r.episode_seconds = 2.0;
  r.pitch = {0.3, 0.1, 0.3, 0.1};  // standing on a slope, rocking by 0.2 rad
  r.roll = {0.0, 0.0, 0.0, 0.0};
  FitnessParams p;
  const double deg = 180.0 / M_PI;
  EXPECT_NEAR(score_episode(r, p).tilt, 0.2 * deg, 1e-12) << "angle: mean |pitch|, the slope included";
  p.tilt = TiltReading::kOscillation;
  EXPECT_NEAR(score_episode(r, p).tilt, 0.1 * deg, 1e-12) << "oscillation: about the mean pitch, the slope left out";
  p.tilt = TiltReading::kRate;
  EXPECT_NEAR(score_episode(r, p).tilt, 0.4 * deg, 1e-12) << "rate: 0.2 rad per 0.5 s";
  // A constant tilt: the slope alone costs nothing in the two other readings.
  r.pitch = {0.25, 0.25, 0.25, 0.25};
  p.tilt = TiltReading::kOscillation;
  EXPECT_EQ(score_episode(r, p).tilt, 0.0);
  p.tilt = TiltReading::kRate;
  EXPECT_EQ(score_episode(r, p).tilt, 0.0);
  // The rate is capped: 2 rad per 10 ms.
  r.control_dt = 0.01;
  r.pitch = {1.0, -1.0, 1.0, -1.0};
  EXPECT_EQ(score_episode(r, p).tilt, kMaxTiltRate);
}

TEST(Fitness, ResultantDistanceCountsEveryDirection) {
  EpisodeRecord r;
  r.control_dt = 0.5;
  r.episode_seconds = 2.0;
  r.pitch = r.roll = {0.0, 0.0, 0.0, 0.0};
  r.forward_start = 0.0;
  r.forward_end = 0.3;
  r.lateral_start = 1.0;
  r.lateral_end = 1.4;  // 0.3 m forward, 0.4 m sideways: 0.5 m in 2 s
  FitnessParams p;
  EXPECT_NEAR(score_episode(r, p).remaining, 50.0 - 15.0, 1e-12) << "x: 0.3 m in 2 s";
  p.distance = DistanceReading::kResultant;
  const EpisodeResult e = score_episode(r, p);
  EXPECT_NEAR(e.remaining, 50.0 - 25.0, 1e-12);
  EXPECT_NEAR(e.distance, 0.3, 1e-15) << "distance stays the forward one";
}

TEST(Fitness, EveryReadingKeepsFallsBelowUprightGaits) {
  for (TiltReading t : {TiltReading::kAngle, TiltReading::kOscillation, TiltReading::kRate}) {
    FitnessParams p;
    p.tilt = t;
    EXPECT_EQ(check_fitness_params(p, 60.0), "") << to_string(t);
    EXPECT_LT(p.alpha1 * max_kept_tilt(p, 60.0) + p.alpha2 * 2.0 * speed_clamp(p), p.fall_penalty) << to_string(t);
  }
  EXPECT_THROW(parse_tilt_reading("wobble", "cfg.toml: fitness.tilt"), InputError);
  EXPECT_EQ(parse_distance_reading("resultant", "x"), DistanceReading::kResultant);
}
