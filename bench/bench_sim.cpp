// Simulation throughput (docs/robot.md#performance): raw physics steps of the
// robot model, and whole episodes with the oscillator and sensors in the
// loop, per engine and solver. Run: build/quadevo_bench --benchmark_filter=Sim
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "eval/episode.hpp"
#include "genome/examples.hpp"
#include "genome/expand.hpp"
#include "sim/engine.hpp"

namespace quadevo {
namespace {

// The benchmark's argument: 0 = ODE QuickStep, 1 = ODE Dantzig (both at
// EngineSettings' 5 ms step, as measured before), 2 = ODE Dantzig at 10 ms and
// 3 = MuJoCo at 10 ms (the episode's step).
EngineSettings settings_arg(const benchmark::State& state) {
  EngineSettings s;
  s.solver = state.range(0) == 0 ? PhysicsSolver::kQuickStep : PhysicsSolver::kDantzig;
  if (state.range(0) >= 2) s.step_seconds = 0.01;
  if (state.range(0) == 3) s.engine = PhysicsEngine::kMuJoCo;
  return s;
}

std::string engine_label(const EngineSettings& s) {
  const std::string step = std::to_string(static_cast<int>(std::lround(s.step_seconds * 1000))) + " ms";
  if (s.engine == PhysicsEngine::kMuJoCo) return "mujoco " + step;
  return std::string(to_string(s.solver)) + " " + step;
}

// A trot-like target sequence (rad): swinging legs with feet leaving the ground.
JointAngles trot_targets(const Robot& r, int step, double dt) {
  JointAngles t = stance_angles(r);
  const double phase = 2.0 * M_PI * 1.5 * step * dt;
  for (int leg = 0; leg < kLegs; ++leg) {
    const double sign = (leg == 0 || leg == 3) ? 1.0 : -1.0;
    auto& a = t[static_cast<std::size_t>(leg)];
    a[kHipX] += 0.15 * sign * std::sin(phase);
    a[kKnee] += 0.3 * std::max(0.0, sign * std::cos(phase));
    a[kAnkle] = a[kKnee] - a[kHipX];
  }
  return t;
}

// Raw physics: one iteration = one physics step (collision + solver + servo
// update); the robot is reset every 2 s of simulated time outside the timing.
void SimPhysicsStep(benchmark::State& state, const char* terrain, bool trot) {
  const Robot robot = default_robot();
  const EngineSettings settings = settings_arg(state);
  auto engine = make_engine(robot, parse_terrain(terrain, "bench"), settings);
  const JointAngles stance = stance_angles(robot);
  constexpr int kStepsPerReset = 400;
  int i = 0;
  for (auto _ : state) {
    engine->step(trot ? trot_targets(robot, i, settings.step_seconds) : stance);
    if (++i == kStepsPerReset) {
      state.PauseTiming();
      engine->reset(0);
      i = 0;
      state.ResumeTiming();
    }
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(engine_label(settings) + ", " + terrain + (trot ? ", trotting" : ", standing"));
}

// No neurons: the robot holds its stance for the whole episode.
Network stance_network() {
  Network n;
  n.joint_begin = {0};
  n.motor_begin = {0};
  n.sensor_begin = {0};
  return n;
}

// One iteration = one whole 10 s episode (1000 samples, 2000 physics steps;
// both gaits keep standing, so no episode ends early).
void SimEpisode(benchmark::State& state, const char* terrain, bool walking) {
  World world = default_world(parse_terrain(terrain, "bench"));
  const EngineSettings settings = settings_arg(state);
  world.episode.solver = settings.solver;
  world.episode.engine = settings.engine;  // episodes step at 10 ms whatever the argument
  EpisodeRunner runner(world);
  const Network net = walking ? expand(reference_walking_genome()) : stance_network();
  runner.run(net);  // warm-up: sizes every buffer
  long samples = 0;
  for (auto _ : state) {
    const EpisodeResult r = runner.run(net);
    samples += r.samples;
    benchmark::DoNotOptimize(r.fitness);
  }
  state.counters["episodes/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["physics_steps/s"] = benchmark::Counter(
      static_cast<double>(samples * world.episode.physics_substeps), benchmark::Counter::kIsRate);
  state.SetLabel(engine_label(engine_settings(world.episode)) + ", " + terrain + (walking ? ", walking" : ", standing"));
}

BENCHMARK_CAPTURE(SimPhysicsStep, flat_standing, "flat", false)->Arg(0)->Arg(1)->Arg(2)->Arg(3);
BENCHMARK_CAPTURE(SimPhysicsStep, flat_trotting, "flat", true)->Arg(0)->Arg(1)->Arg(2)->Arg(3);
BENCHMARK_CAPTURE(SimPhysicsStep, rough_trotting, "rough", true)->Arg(0)->Arg(1)->Arg(2)->Arg(3);
BENCHMARK_CAPTURE(SimEpisode, flat_walking, "flat", true)->Arg(0)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SimEpisode, flat_standing, "flat", false)->Arg(0)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SimEpisode, rough_slope14_standing, "rough+slope:14", false)->Arg(0)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace quadevo
