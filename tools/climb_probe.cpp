// Issue 13, step 1: can this robot climb at all? An open-loop parametric gait
// (no CPG, no evolution) searched directly on a slope, in both engines and
// with stronger servos, and the diagnosis of where it fails: the share of time
// each joint is at its torque or speed limit, foot slip, the tilt margin
// and the joint angles against their limits, as `simulate --diagnose` measures
// them (eval/diagnostics.hpp). The gait is a Controller run by the one control
// loop. Writes one JSON object per case and the table docs/robot.md shows:
//   build/quadevo_climb_probe 200 docs/results/climb
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/files.hpp"
#include "core/rng.hpp"
#include "eval/diagnostics.hpp"
#include "eval/episode.hpp"
#include "eval/world.hpp"
#include "sim/robot.hpp"
#include "sim/terrain.hpp"

namespace quadevo {
namespace {

// A periodic gait around the stance: leg L's hip-x swings with phase
// phi_L = phase_offset[L] + 2 pi f t; the knee lifts during the swing half;
// the ankle keeps the sole parallel to the body; `lean` biases hip-x (rad).
struct GaitParams {
  double freq = 1.0;       // Hz
  double hip_amp = 0.3;    // rad
  double knee_amp = 0.4;   // rad, extra flexion at mid-swing
  double knee_phase = 0.0; // rad, shift of the lift against the swing
  double lean = 0.0;       // rad added to every hip-x
  double knee_bias = 0.0;  // rad added to every knee
  int pattern = 0;         // 0 trot (diagonals together), 1 walk (quarter phases), 2 pace
};

constexpr double kPi = 3.14159265358979323846;

std::array<double, kLegs> leg_phases(int pattern) {
  // Legs: 0 FL, 1 FR, 2 HL, 3 HR (cpg/network.hpp).
  if (pattern == 0) return {0.0, kPi, kPi, 0.0};
  if (pattern == 1) return {0.0, kPi, 1.5 * kPi, 0.5 * kPi};
  return {0.0, kPi, 0.0, kPi};
}

void gait_targets(const GaitParams& p, const JointAngles& stance, double t, JointAngles& out) {
  const auto ph = leg_phases(p.pattern);
  for (int leg = 0; leg < kLegs; ++leg) {
    const double phi = 2 * kPi * p.freq * t + ph[static_cast<std::size_t>(leg)];
    auto& a = out[static_cast<std::size_t>(leg)];
    const auto& s = stance[static_cast<std::size_t>(leg)];
    a[kHipY] = s[kHipY];
    a[kHipX] = s[kHipX] + p.lean + p.hip_amp * std::sin(phi);
    a[kKnee] = s[kKnee] + p.knee_bias + p.knee_amp * std::max(0.0, std::sin(phi + p.knee_phase));
    a[kAnkle] = a[kKnee] - a[kHipX];  // sole pitch = hip_x - knee + ankle = 0
  }
}

// The gait as a Controller of the one control loop (eval/episode.hpp): the
// episode, its fall rule and the diagnosis are the same as for any genome.
class GaitController final : public Controller {
 public:
  GaitController(const GaitParams& p, const JointAngles& stance, double dt) : p_(p), stance_(stance), dt_(dt) {}
  void reset() override { k_ = 0; }
  void step(const SensorInputs&, const JointAngles&, JointAngles& targets) override {
    gait_targets(p_, stance_, dt_ * static_cast<double>(k_++), targets);
  }

 private:
  GaitParams p_;
  JointAngles stance_;
  double dt_;
  long k_ = 0;
};

struct Outcome {
  EpisodeResult result;
  GaitDiagnostics diagnostics;
};

Outcome run(EpisodeRunner& runner, const World& world, const GaitParams& p) {
  GaitController gait(p, stance_angles(world.robot), world.episode.control_dt);
  Outcome o;
  DiagnosticsRecorder recorder(world, o.diagnostics);
  EpisodeObserver* observers[] = {&recorder};
  o.result = runner.run(gait, observers);
  return o;
}

// Up the slope without falling, in m per 10 s.
double score(const Outcome& o) {
  const EpisodeResult& r = o.result;
  return r.fell || r.diverged ? r.distance - 10.0 + r.sim_seconds : r.distance;
}

GaitParams random_params(Rng& rng) {
  GaitParams p;
  p.freq = rng.uniform(0.5, 2.5);
  p.hip_amp = rng.uniform(0.05, 0.6);
  p.knee_amp = rng.uniform(0.0, 1.0);
  p.knee_phase = rng.uniform(-kPi, kPi);
  p.lean = rng.uniform(-0.4, 0.4);
  p.knee_bias = rng.uniform(-0.2, 0.6);
  p.pattern = static_cast<int>(rng.below(3));
  return p;
}

GaitParams perturb(Rng& rng, GaitParams p, double scale) {
  p.freq = std::clamp(p.freq + scale * rng.normal() * 0.3, 0.3, 3.0);
  p.hip_amp = std::clamp(p.hip_amp + scale * rng.normal() * 0.08, 0.0, 0.8);
  p.knee_amp = std::clamp(p.knee_amp + scale * rng.normal() * 0.1, 0.0, 1.2);
  p.knee_phase += scale * rng.normal() * 0.4;
  p.lean = std::clamp(p.lean + scale * rng.normal() * 0.06, -0.6, 0.6);
  p.knee_bias = std::clamp(p.knee_bias + scale * rng.normal() * 0.06, -0.2, 0.8);
  return p;
}

nlohmann::json to_json(const GaitParams& p) {
  return {{"freq_hz", p.freq}, {"hip_amp", p.hip_amp}, {"knee_amp", p.knee_amp}, {"knee_phase", p.knee_phase},
          {"lean", p.lean}, {"knee_bias", p.knee_bias}, {"pattern", p.pattern == 0 ? "trot" : p.pattern == 1 ? "walk" : "pace"}};
}

nlohmann::ordered_json to_json(const Outcome& o) {
  return {{"distance_m", o.result.distance}, {"fell", o.result.fell || o.result.diverged},
          {"seconds", o.result.sim_seconds}, {"diagnostics", diagnostics_json(o.diagnostics)}};
}

// Random search then a (1+1) hill climb, seeded: the same output every run.
nlohmann::ordered_json search(const std::string& terrain_text, PhysicsEngine engine_kind, double torque, int budget) {
  World world = default_world(parse_terrain(terrain_text, "probe"));
  world.robot.servo.max_torque = torque;
  world.episode.engine = engine_kind;
  world.episode.seconds = 10.0;
  EpisodeRunner runner(world);
  // The case's own stream: keyed by the torque, the engine and every character of the terrain.
  std::uint64_t terrain_key = 0xcbf29ce484222325ULL;  // FNV-1a
  for (unsigned char ch : terrain_text) terrain_key = (terrain_key ^ ch) * 0x100000001b3ULL;
  Rng rng = Rng::stream(13, {static_cast<std::uint64_t>(torque * 10), static_cast<std::uint64_t>(engine_kind), terrain_key});
  GaitParams best = random_params(rng);
  double best_score = score(run(runner, world, best));
  for (int i = 0; i < budget / 2; ++i) {
    const GaitParams p = random_params(rng);
    const double s = score(run(runner, world, p));
    if (s > best_score) best = p, best_score = s;
  }
  for (int i = 0; i < budget / 2; ++i) {
    const GaitParams p = perturb(rng, best, 1.0 - 0.8 * i / (budget / 2.0));
    const double s = score(run(runner, world, p));
    if (s > best_score) best = p, best_score = s;
  }
  // The best gait in the other engine: is what it found a property of the engine?
  World other = world;
  other.episode.engine = engine_kind == PhysicsEngine::kOde ? PhysicsEngine::kMuJoCo : PhysicsEngine::kOde;
  EpisodeRunner other_runner(other);
  const Outcome elsewhere = run(other_runner, other, best);
  return {{"terrain", terrain_text},
          {"engine", to_string(engine_kind)},
          {"max_torque", torque},
          {"episodes", budget + 3},
          {"gait", to_json(best)},
          {"result", to_json(run(runner, world, best))},
          {"in_other_engine", {{"engine", to_string(other.episode.engine)},
                               {"distance_m", elsewhere.result.distance},
                               {"fell", elsewhere.result.fell || elsewhere.result.diverged}}}};
}

// The table of docs/robot.md: the best gait's distance per terrain, engine and torque.
std::string markdown_table(const nlohmann::ordered_json& cases) {
  std::vector<std::string> terrains, columns;
  for (const auto& c : cases) {
    const std::string t = c["terrain"], col = std::string(c["engine"]) + " " + format_double(c["max_torque"].get<double>()) + " N·m";
    if (std::find(terrains.begin(), terrains.end(), t) == terrains.end()) terrains.push_back(t);
    if (std::find(columns.begin(), columns.end(), col) == columns.end()) columns.push_back(col);
  }
  std::string md = "| terrain |";
  for (const auto& c : columns) {
    md += ' ';
    md += c;
    md += " |";
  }
  md += "\n| --- |";
  for (std::size_t i = 0; i < columns.size(); ++i) md += " --- |";
  md += "\n";
  for (const auto& t : terrains) {
    md += "| ";
    md += t;
    md += " |";
    for (const auto& col : columns)
      for (const auto& c : cases)
        if (c["terrain"] == t && std::string(c["engine"]) + " " + format_double(c["max_torque"].get<double>()) + " N·m" == col) {
          const std::string here = format_number("%.2f", c["result"]["distance_m"].get<double>());
          const std::string there = format_number("%.2f", c["in_other_engine"]["distance_m"].get<double>());
          const std::string other = c["in_other_engine"]["engine"];
          md.append(" ").append(here).append(c["result"]["fell"].get<bool>() ? " (fell)" : "");
          md.append("; in ").append(other).append(" ").append(there);
          md.append(c["in_other_engine"]["fell"].get<bool>() ? " (fell)" : "").append(" |");
        }
    md += "\n";
  }
  return md;
}

}  // namespace
}  // namespace quadevo

int main(int argc, char** argv) {
  using namespace quadevo;
  if (argc != 3) {
    std::fprintf(stderr, "usage: quadevo_climb_probe EPISODES_PER_CASE OUT_DIR (writes OUT_DIR/probe.json and probe.md)\n");
    return 2;
  }
  const int budget = std::atoi(argv[1]);
  const std::filesystem::path out_dir = argv[2];
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const char* terrain : {"flat", "rough+slope:14", "rough+slope:20", "course:flat(1m),rough+slope:14(9m)",
                              "course:flat(1m),rough+slope:20(9m)"}) {
    for (PhysicsEngine e : {PhysicsEngine::kOde, PhysicsEngine::kMuJoCo}) {
      for (double torque : {6.0, 10.0, 15.0}) {
        out.push_back(search(terrain, e, torque, budget));
        std::fprintf(stderr, "%s %s %.0f N*m: %.2f m%s\n", terrain, to_string(e), torque,
                     out.back()["result"]["distance_m"].get<double>(), out.back()["result"]["fell"].get<bool>() ? " (fell)" : "");
      }
    }
  }
  std::filesystem::create_directories(out_dir);
  write_file_atomic(out_dir / "probe.json", out.dump(1) + "\n");
  write_file_atomic(out_dir / "probe.md",
                    "Made by `build/quadevo_climb_probe " + std::to_string(budget) + " " + out_dir.string() +
                        "` (tools/climb_probe.cpp) from probe.json; do not edit.\n\n"
                        "Distance (m) up the slope in 10 s of the best open-loop gait per case, found in the column's "
                        "engine; after the semicolon, the same gait in the other engine:\n\n" +
                        markdown_table(out));
  return 0;
}
