#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>
#include <thread>

#include <mujoco/mujoco.h>

#include "common/counting_allocator.hpp"
#include "core/error.hpp"
#include "cpg/joint_map.hpp"
#include "eval/episode.hpp"
#include "eval/fitness.hpp"
#include "genome/examples.hpp"
#include "genome/expand.hpp"

using namespace quadevo;


namespace {

// No neurons: every joint holds its stance (eqs. 5-8 fallbacks).
Network stance_network() {
  Network n;
  n.joint_begin = {0};
  n.motor_begin = {0};
  n.sensor_begin = {0};
  return n;
}

// hip_x: a mutually inhibiting '+' pair (Matsuoka, oscillates at ~1 Hz);
// knee: one '+' neuron inhibited by hip_x's first neuron, fed by its own foot.
Genome oscillating_genome() { return reference_walking_genome(); }

void expect_identical(const EpisodeResult& a, const EpisodeResult& b) {
  // Bitwise: the determinism contract is bit-identical results.
  EXPECT_EQ(std::memcmp(&a.fitness, &b.fitness, sizeof(double)), 0) << a.fitness << " vs " << b.fitness;
  EXPECT_EQ(std::memcmp(&a.tilt, &b.tilt, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&a.remaining, &b.remaining, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&a.distance, &b.distance, sizeof(double)), 0);
  EXPECT_EQ(a.fell, b.fell);
  EXPECT_EQ(a.diverged, b.diverged);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.sim_seconds, b.sim_seconds);
}

double stddev(const Trace& t, const std::string& column) {
  std::size_t c = 0;
  while (c < t.columns.size() && t.columns[c] != column) ++c;
  if (c == t.columns.size()) ADD_FAILURE() << "no column " << column;
  double s = 0.0, s2 = 0.0;
  for (const auto& row : t.rows) {
    s += row[c];
    s2 += row[c] * row[c];
  }
  const double n = static_cast<double>(t.rows.size());
  return std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n)));
}

}  // namespace

TEST(Episode, StanceStandsTheWholeEpisode) {
  EpisodeRunner runner(default_world());
  const EpisodeResult r = runner.run(stance_network());
  EXPECT_FALSE(r.fell);
  EXPECT_FALSE(r.diverged);
  EXPECT_EQ(r.samples, 1000);
  EXPECT_DOUBLE_EQ(r.sim_seconds, 10.0);
  EXPECT_LT(r.tilt, 0.5);                     // deg
  EXPECT_LT(std::fabs(r.distance), 0.01);     // m
  EXPECT_NEAR(r.remaining, 50.0, 0.1);        // nothing of Upsilon covered
  EXPECT_NEAR(r.fitness, 0.75 * r.tilt + 0.25 * r.remaining, 1e-12);
}

TEST(Episode, SlopeTiltCountsInBeta) {
  EpisodeRunner runner(default_world(parse_terrain("slope:14", "t")));
  const EpisodeResult r = runner.run(stance_network());
  EXPECT_FALSE(r.fell);
  EXPECT_NEAR(r.tilt, 14.0, 1.5);  // the tilt sensor measures the absolute pitch
}

TEST(Episode, OscillatingNetworkMovesTheLegs) {
  World w = default_world();
  EpisodeRunner runner(w);
  const Network net = expand(oscillating_genome());
  Trace trace;
  const EpisodeResult r = runner.run(net, &trace);
  ASSERT_FALSE(r.diverged);
  ASSERT_GT(r.samples, 100);
  EXPECT_GT(stddev(trace, "leg1.hip_x.target"), 0.05);  // rad
  EXPECT_GT(stddev(trace, "leg1.hip_x.angle"), 0.04);
  EXPECT_GT(stddev(trace, "leg4.knee.angle"), 0.01);
  EXPECT_GT(stddev(trace, "leg1.hip_x.n0.y"), 0.05);  // a neuron output y
  // The ankle follows eq. 8 (knee - hip_x) when only 2 joints evolve.
  const auto& row = trace.rows[300];
  auto col = [&](const std::string& name) {
    for (std::size_t c = 0; c < trace.columns.size(); ++c)
      if (trace.columns[c] == name) return row[c];
    ADD_FAILURE() << name;
    return 0.0;
  };
  EXPECT_NEAR(col("leg2.ankle.target"), col("leg2.knee.target") - col("leg2.hip_x.target"), 1e-12);
  // Moving legs move the body: it tilts more than a statue, or travels.
  const EpisodeResult still = runner.run(stance_network());
  EXPECT_TRUE(r.tilt > 2.0 * still.tilt || std::fabs(r.distance) > 0.05) << r.tilt << " " << r.distance;
}

TEST(Episode, TraceHasTheDocumentedColumnsAndOneRowPerSample) {
  World w = default_world();
  w.episode.seconds = 0.5;
  EpisodeRunner runner(w);
  const Network net = expand(oscillating_genome());
  Trace t;
  const EpisodeResult r = runner.run(net, &t);
  ASSERT_EQ(t.columns.size(), 10u + 4u + 32u + static_cast<std::size_t>(net.neuron_count()));
  EXPECT_EQ(t.columns[0], "t");
  EXPECT_EQ(t.columns[3], "z");
  EXPECT_EQ(t.columns[4], "roll");
  EXPECT_EQ(t.columns[5], "pitch");
  EXPECT_EQ(t.columns[9], "wz");
  EXPECT_EQ(t.columns[10], "leg1.contact");
  EXPECT_EQ(t.columns[14], "leg1.hip_y.target");
  EXPECT_EQ(t.columns[15], "leg1.hip_y.angle");
  EXPECT_EQ(t.columns.back(), net.neuron_name(net.neuron_count() - 1) + ".y");
  EXPECT_EQ(static_cast<int>(t.rows.size()), r.samples);
  EXPECT_EQ(r.samples, 50);
  EXPECT_DOUBLE_EQ(t.rows[0][0], 0.0);
  EXPECT_DOUBLE_EQ(t.rows[49][0], 0.49);
  for (const auto& row : t.rows) ASSERT_EQ(row.size(), t.columns.size());
  const std::string csv = t.to_csv();
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 51);
  EXPECT_EQ(csv.rfind("t,x,y,z,roll,pitch,yaw,wx,wy,wz,leg1.contact,", 0), 0u);
}

TEST(Episode, BitIdenticalRepeatedFreshAndInThreads) {
  const World w = default_world(parse_terrain("rough:seed=5+slope:5", "t"));
  const Network net = expand(oscillating_genome());
  EpisodeRunner runner(w);
  const EpisodeResult first = runner.run(net);
  runner.run(stance_network());  // something else in between
  expect_identical(first, runner.run(net));
  EpisodeRunner fresh(w);
  expect_identical(first, fresh.run(net));

  EpisodeResult in_thread[2];
  std::thread t0([&] { in_thread[0] = EpisodeRunner(w).run(net); });
  std::thread t1([&] { in_thread[1] = EpisodeRunner(w).run(net); });
  t0.join();
  t1.join();
  expect_identical(first, in_thread[0]);
  expect_identical(first, in_thread[1]);
}

TEST(Episode, BitIdenticalInAnotherProcess) {
  const World w = default_world(parse_terrain("rough", "t"));
  const Network net = expand(oscillating_genome());
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(fds[0]);
    const EpisodeResult r = EpisodeRunner(w).run(net);
    const bool ok = ::write(fds[1], &r, sizeof r) == static_cast<ssize_t>(sizeof r);
    ::_exit(ok ? 0 : 1);
  }
  ::close(fds[1]);
  EpisodeResult child;
  ASSERT_EQ(::read(fds[0], &child, sizeof child), static_cast<ssize_t>(sizeof child));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  expect_identical(EpisodeRunner(w).run(net), child);
}

TEST(Episode, SeedChangesOnlyQuickStepNoise) {
  World w = default_world();
  const Network net = expand(oscillating_genome());
  ASSERT_EQ(w.episode.solver, PhysicsSolver::kDantzig);
  const EpisodeResult dantzig = EpisodeRunner(w).run(net);
  w.episode.seed = 12345;
  // Dantzig draws no random numbers: another seed gives the same bits.
  expect_identical(EpisodeRunner(w).run(net), dantzig);
  // QuickStep reorders its constraints with ODE's generator: deterministic
  // per seed, and another seed gives another episode.
  w.episode.solver = PhysicsSolver::kQuickStep;
  const EpisodeResult quick = EpisodeRunner(w).run(net);
  expect_identical(EpisodeRunner(w).run(net), quick);
  w.episode.seed = 0;
  const EpisodeResult quick0 = EpisodeRunner(w).run(net);
  EXPECT_NE(quick0.distance, quick.distance);
  EXPECT_NE(quick0.fitness, quick.fitness);
}

TEST(Episode, WeakServosCollapseAndScoreAsFallen) {
  World w = default_world();
  w.robot.servo.max_torque = 0.3;  // N*m: cannot carry 6 kg
  EpisodeRunner runner(w);
  const EpisodeResult r = runner.run(stance_network());
  EXPECT_TRUE(r.fell);
  EXPECT_FALSE(r.diverged);
  EXPECT_LT(r.samples, 1000);
  EXPECT_GT(r.fitness, w.fitness.fall_penalty);
  const double t_fall = r.samples * w.episode.control_dt;
  EXPECT_NEAR(r.fitness, 0.75 * r.tilt + 0.25 * r.remaining + 1000.0 * (2.0 - t_fall / 10.0), 1e-9);
}

TEST(Episode, DivergenceIsCaughtAndDoesNotPoisonTheNextEpisode) {
  const World w = default_world(parse_terrain("rough", "t"));
  const Network good = expand(oscillating_genome());
  Network bad = good;
  bad.motor_gain[0] = std::nan("");  // a NaN reaches the joint targets
  EpisodeRunner runner(w);
  const EpisodeResult reference = EpisodeRunner(w).run(good);
  const EpisodeResult r = runner.run(bad);
  EXPECT_TRUE(r.diverged);
  EXPECT_EQ(r.fitness, w.fitness.diverged_fitness);
  EXPECT_LT(r.samples, 1000);
  expect_identical(reference, runner.run(good));

  Network huge = good;
  huge.motor_gain[0] = 1e300;  // finite but absurd: clamped into the joint limits
  const EpisodeResult h = runner.run(huge);
  EXPECT_TRUE(std::isfinite(h.fitness));
  expect_identical(reference, runner.run(good));
}

TEST(Episode, RepeatedEpisodesAllocateNothing) {
  EpisodeRunner runner(default_world(parse_terrain("rough", "t")));
  const Network net = expand(oscillating_genome());
  runner.run(net);  // sizes the oscillator's buffers for this network
  const long before = test::heap_allocations();
  const EpisodeResult r = runner.run(net);
  EXPECT_EQ(test::heap_allocations() - before, 0);
  EXPECT_EQ(r.samples, 1000);
}

TEST(Episode, RepeatedEpisodesWithTheRealityGapAllocateNothing) {
  World w = default_world(parse_terrain("rough", "t"));
  w.episode.sensor_noise_deg = 1.0;
  w.episode.contact_error = 0.05;
  w.episode.control_delay_samples = 3;
  EpisodeRunner runner(w);
  const Network net = expand(oscillating_genome());
  runner.run(net);
  const long before = test::heap_allocations();
  const EpisodeResult r = runner.run(net);
  EXPECT_EQ(test::heap_allocations() - before, 0);
  EXPECT_EQ(r.samples, 1000);
}

// MuJoCo allocates through mju_malloc (C malloc), which operator new above
// does not see: count it through MuJoCo's own allocation hook.
static std::atomic<long> g_mujoco_allocations{0};
static void* counting_mujoco_malloc(std::size_t n) {
  g_mujoco_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::aligned_alloc(64, (n + 63) / 64 * 64);  // MuJoCo's own alignment
}

TEST(Episode, RepeatedMujocoEpisodesAllocateNothing) {
  for (MujocoServo servo : {MujocoServo::kRotor, MujocoServo::kJoint}) {
    SCOPED_TRACE(to_string(servo));
    World w = default_world(parse_terrain("rough", "t"));
    w.episode.engine = PhysicsEngine::kMuJoCo;
    w.episode.mujoco_servo = servo;
    EpisodeRunner runner(w);
    const Network net = expand(oscillating_genome());
    runner.run(net);
    mju_user_malloc = &counting_mujoco_malloc;  // mju_free still frees with free()
    const long before = test::heap_allocations(), mujoco_before = g_mujoco_allocations.load();
    const EpisodeResult r = runner.run(net);
    const long news = test::heap_allocations() - before, mallocs = g_mujoco_allocations.load() - mujoco_before;
    EpisodeRunner another(w);  // building an engine does allocate: the hook sees it
    EXPECT_GT(g_mujoco_allocations.load() - mujoco_before, 0);
    mju_user_malloc = nullptr;
    EXPECT_EQ(news, 0);
    EXPECT_EQ(mallocs, 0);
    EXPECT_EQ(r.samples, 1000);
    EXPECT_FALSE(r.diverged);
  }
}

TEST(Episode, BadWorldIsAnInputError) {
  World w = default_world();
  w.episode.physics_substeps = 0;
  EXPECT_THROW(EpisodeRunner{w}, InputError);
  w = default_world();
  w.fitness.fall_penalty = 10.0;
  EXPECT_THROW(EpisodeRunner{w}, InputError);
}
