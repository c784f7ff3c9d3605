// The reality gap of EpisodeSettings (sensor noise, contact errors, control
// delay; docs/deploy.md#robustness): off, nothing changes; on, it acts on
// what the controller sees and sends, deterministically per episode seed.
#include <gtest/gtest.h>

#include <cstring>

#include "core/error.hpp"
#include "eval/episode.hpp"
#include "genome/examples.hpp"
#include "genome/expand.hpp"

using namespace quadevo;

namespace {

World walking_world(double seconds) {
  World w = default_world();
  w.episode.seconds = seconds;
  return w;
}

EpisodeResult run(const World& w, const Network& net, Trace* trace = nullptr) {
  EpisodeRunner runner(w);
  return runner.run(net, trace);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The reference gait with a pitch and a roll synapse, so that tilt noise reaches it.
Genome tilt_sensing_genome() {
  Genome g = reference_walking_genome();
  g.joints[0].neurons[0].sensory.push_back({SensorSource::kPitch, 0.5});
  g.joints[0].neurons[1].sensory.push_back({SensorSource::kRoll, 0.5});
  return g;
}

// Every operator 0: Theta = 0, the targets are the stance (eqs. 5-8 included).
Genome stance_genome() {
  Genome g = reference_walking_genome();
  for (auto& j : g.joints)
    for (auto& n : j.neurons) n.op = 0;
  return g;
}

std::size_t col(const Trace& t, const std::string& name) {
  for (std::size_t c = 0; c < t.columns.size(); ++c)
    if (t.columns[c] == name) return c;
  ADD_FAILURE() << name;
  return 0;
}

}  // namespace

TEST(RealityGap, ZeroGapIsTheIdealEpisodeAndNoiseIsSeeded) {
  const Network net = expand(tilt_sensing_genome());
  const World ideal = walking_world(5.0);
  const EpisodeResult base = run(ideal, net);
  World noisy = ideal;
  noisy.episode.sensor_noise_deg = 2.0;
  const EpisodeResult a = run(noisy, net), b = run(noisy, net);
  EXPECT_TRUE(same_bits(a.distance, b.distance)) << "same seed, same noise";
  EXPECT_FALSE(same_bits(a.distance, base.distance)) << "noise must change the episode";
  noisy.episode.seed = 7;
  EXPECT_FALSE(same_bits(run(noisy, net).distance, a.distance)) << "the seed drives the noise";
  // Noise is on what the controller reads, not on the recorded tilt: with
  // noise 0 and the seed changed, Dantzig's episode is the ideal one.
  World seeded = ideal;
  seeded.episode.seed = 7;
  EXPECT_TRUE(same_bits(run(seeded, net).distance, base.distance));
}

TEST(RealityGap, ContactErrorOneFlipsEveryReadingWhateverTheSeed) {
  const Network net = expand(reference_walking_genome());
  World w = walking_world(3.0);
  w.episode.contact_error = 1.0;
  const EpisodeResult a = run(w, net);
  w.episode.seed = 99;
  const EpisodeResult b = run(w, net);
  EXPECT_TRUE(same_bits(a.distance, b.distance));
  EXPECT_FALSE(same_bits(a.distance, run(walking_world(3.0), net).distance));
}

TEST(RealityGap, DelayedTargetsReachTheServosLate) {
  // With a delay of D samples the servos hold the stance for the first D
  // samples: the body moves exactly as under a controller that sends the
  // stance, and differs afterwards.
  const int delay = 30;
  World w = walking_world(1.0);
  w.episode.control_delay_samples = delay;
  Trace delayed, standing;
  run(w, expand(reference_walking_genome()), &delayed);
  run(walking_world(1.0), expand(stance_genome()), &standing);
  const std::size_t z = col(delayed, "z"), knee = col(delayed, "leg1.knee.angle");
  for (int k = 0; k <= delay; ++k) {
    EXPECT_TRUE(same_bits(delayed.rows[static_cast<std::size_t>(k)][z], standing.rows[static_cast<std::size_t>(k)][z])) << k;
    EXPECT_TRUE(same_bits(delayed.rows[static_cast<std::size_t>(k)][knee], standing.rows[static_cast<std::size_t>(k)][knee])) << k;
  }
  bool differs = false;
  for (std::size_t k = delay + 1; k < delayed.rows.size(); ++k) differs |= !same_bits(delayed.rows[k][knee], standing.rows[k][knee]);
  EXPECT_TRUE(differs);
  // The trace records what the controller computed (not yet sent): it moves from the start.
  const std::size_t target = col(delayed, "leg1.hip_x.target");
  EXPECT_FALSE(same_bits(delayed.rows[5][target], standing.rows[5][target]));
}

TEST(RealityGap, BadValuesAreInputErrors) {
  World w = default_world();
  w.episode.sensor_noise_deg = -1.0;
  EXPECT_THROW(validate_world(w, "t"), InputError);
  w = default_world();
  w.episode.contact_error = 1.5;
  EXPECT_THROW(validate_world(w, "t"), InputError);
  w = default_world();
  w.episode.control_delay_samples = -1;
  EXPECT_THROW(validate_world(w, "t"), InputError);
}
