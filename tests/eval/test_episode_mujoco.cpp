// Episodes with engine = mujoco: the reference gait walks there too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "eval/episode.hpp"
#include "genome/examples.hpp"
#include "genome/expand.hpp"

using namespace quadevo;

TEST(EpisodeMujoco, ReferenceGaitWalksForwardWithoutDiverging) {
  World ode_world = default_world();
  World mj_world = default_world();
  mj_world.episode.engine = PhysicsEngine::kMuJoCo;
  const Network net = expand(reference_walking_genome());
  EpisodeRunner ode(ode_world), mj(mj_world);
  const EpisodeResult a = ode.run(net), b = mj.run(net);
  EXPECT_FALSE(b.diverged);
  EXPECT_FALSE(b.fell);
  EXPECT_EQ(b.samples, mj_world.episode.sample_count());
  // The same gait, another engine: forward, and the same order of magnitude
  // (ODE 0.81 m, MuJoCo 0.42 m in 10 s; docs/performance.md#mujoco).
  EXPECT_GT(b.distance, 0.2) << "ODE " << a.distance << " m";
  EXPECT_GT(b.distance, 0.25 * a.distance) << "ODE " << a.distance << " m, MuJoCo " << b.distance << " m";
  EXPECT_LT(b.distance, 4.0 * a.distance) << "ODE " << a.distance << " m, MuJoCo " << b.distance << " m";
  std::printf("reference gait 10 s on flat: ODE %.3f m (tilt %.3f deg), MuJoCo %.3f m (tilt %.3f deg)\n", a.distance,
              a.tilt, b.distance, b.tilt);
  // Deterministic: a repeat gives the same bits.
  const EpisodeResult again = mj.run(net);
  EXPECT_EQ(again.fitness, b.fitness);
  EXPECT_EQ(again.distance, b.distance);
}
