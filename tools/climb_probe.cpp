// Issue 13, step 1: can this robot climb at all? An open-loop parametric gait
// (no CPG, no evolution) searched directly on a slope, in both engines and
// with stronger servos, and the diagnosis of where it fails: the share of time
// each joint is torque-limited or speed-limited, foot slip, the pitch margin
// and the joint angles against their limits. Prints one JSON object per case;
// docs/robot.md#slopes quotes docs/results/climb/probe.json, which is this
// program's output:  build/quadevo_climb_probe > docs/results/climb/probe.json
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/rng.hpp"
#include "sim/engine.hpp"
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

struct Diagnosis {
  double distance = 0.0;  // m along x
  bool fell = false;
  double seconds = 0.0;
  double max_abs_pitch_deg = 0.0, fall_tilt_deg = 60.0;
  std::array<double, kJointsPerLeg> torque_limited{};  // share of samples per joint type
  std::array<double, kJointsPerLeg> speed_limited{};
  std::array<double, kJointsPerLeg> at_limit{};        // within 0.05 rad of a joint limit
  double slip_speed = 0.0;  // m/s, mean foot speed while in contact
  double contact_share = 0.0;
};

// One 10 s episode of the gait; the servo model says whether a joint was
// limited: commanded speed kp*(target-angle) above max_speed is speed-limited;
// a joint that moves at under half its (unsaturated) command while the
// command is large is torque-limited.
Diagnosis run(Engine& engine, const Robot& robot, const GaitParams& p, double seconds) {
  const double dt = engine.settings().step_seconds;
  const int steps = static_cast<int>(std::lround(seconds / dt));
  const JointAngles stance = stance_angles(robot);
  engine.reset(0);
  SensorReadings s;
  engine.read_sensors(s);
  const double x0 = s.position[0];
  const double fall_height = 0.5 * engine.stance_height();
  JointAngles targets{}, before{}, after{};
  std::vector<BodyPose> poses, last;
  engine.read_body_poses(last);
  Diagnosis d;
  int samples = 0, contact_samples = 0;
  double slip_sum = 0.0;
  const std::array<JointLimit, kJointsPerLeg> limits = {robot.limits[kHipY], robot.limits[kHipX], robot.limits[kKnee], robot.limits[kAnkle]};
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    gait_targets(p, stance, t, targets);
    engine.read_joint_angles(before);
    engine.step(targets);
    if (engine.diverged()) break;
    engine.read_joint_angles(after);
    engine.read_sensors(s);
    engine.read_body_poses(poses);
    ++samples;
    for (int leg = 0; leg < kLegs; ++leg) {
      for (int j = 0; j < kJointsPerLeg; ++j) {
        const auto L = static_cast<std::size_t>(leg), J = static_cast<std::size_t>(j);
        const double target = std::clamp(targets[L][J], limits[J].lo, limits[J].hi);
        const double command = robot.servo.kp * (target - before[L][J]);
        const double moved = (after[L][J] - before[L][J]) / dt;
        if (std::fabs(command) > robot.servo.max_speed) d.speed_limited[J] += 0.25;
        const double want = std::clamp(command, -robot.servo.max_speed, robot.servo.max_speed);
        if (std::fabs(want) > 0.5 && moved * want < 0.5 * want * want) d.torque_limited[J] += 0.25;
        if (after[L][J] < limits[J].lo + 0.05 || after[L][J] > limits[J].hi - 0.05) d.at_limit[J] += 0.25;
      }
      if (s.contact[static_cast<std::size_t>(leg)]) {
        // Feet are bodies 3, 6, 9, 12 (torso, then thigh, shank, foot per leg).
        const auto f = static_cast<std::size_t>(3 + 3 * leg);
        const double vx = (poses[f].position[0] - last[f].position[0]) / dt;
        const double vy = (poses[f].position[1] - last[f].position[1]) / dt;
        slip_sum += std::hypot(vx, vy);
        ++contact_samples;
      }
    }
    last = poses;
    d.max_abs_pitch_deg = std::max(d.max_abs_pitch_deg, std::fabs(s.pitch) * 180.0 / kPi);
    d.distance = s.position[0] - x0;
    d.seconds = (k + 1) * dt;
    if (s.height_above_ground < fall_height || std::fabs(s.pitch) > kPi / 3 || std::fabs(s.roll) > kPi / 3) {
      d.fell = true;
      break;
    }
  }
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const auto J = static_cast<std::size_t>(j);
    d.torque_limited[J] /= std::max(samples, 1);
    d.speed_limited[J] /= std::max(samples, 1);
    d.at_limit[J] /= std::max(samples, 1);
  }
  d.slip_speed = contact_samples ? slip_sum / contact_samples : 0.0;
  d.contact_share = samples ? contact_samples / (4.0 * samples) : 0.0;
  return d;
}

// Up the slope without falling, in m per 10 s.
double score(const Diagnosis& d) { return d.fell ? d.distance - 10.0 + d.seconds : d.distance; }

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

nlohmann::json to_json(const Diagnosis& d) {
  const char* names[] = {"hip_y", "hip_x", "knee", "ankle"};
  nlohmann::json torque, speed, limit;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    torque[names[j]] = d.torque_limited[static_cast<std::size_t>(j)];
    speed[names[j]] = d.speed_limited[static_cast<std::size_t>(j)];
    limit[names[j]] = d.at_limit[static_cast<std::size_t>(j)];
  }
  return {{"distance_m", d.distance}, {"fell", d.fell}, {"seconds", d.seconds}, {"max_abs_pitch_deg", d.max_abs_pitch_deg},
          {"pitch_margin_deg", d.fall_tilt_deg - d.max_abs_pitch_deg}, {"torque_limited_share", torque},
          {"speed_limited_share", speed}, {"near_joint_limit_share", limit}, {"foot_slip_m_per_s", d.slip_speed},
          {"foot_contact_share", d.contact_share}};
}

// Random search then a (1+1) hill climb, seeded: the same output every run.
nlohmann::json search(const std::string& terrain_text, PhysicsEngine engine_kind, double torque, int budget) {
  Robot robot;
  robot.servo.max_torque = torque;
  EngineSettings es;
  es.engine = engine_kind;
  es.step_seconds = 0.01;
  es.solver = PhysicsSolver::kDantzig;
  const TerrainSpec terrain = parse_terrain(terrain_text, "probe");
  auto engine = make_engine(robot, terrain, es);
  Rng rng = Rng::stream(13, {static_cast<std::uint64_t>(torque * 10), static_cast<std::uint64_t>(engine_kind),
                             static_cast<std::uint64_t>(terrain_text.size())});
  GaitParams best = random_params(rng);
  double best_score = score(run(*engine, robot, best, 10.0));
  for (int i = 0; i < budget / 2; ++i) {
    const GaitParams p = random_params(rng);
    const double s = score(run(*engine, robot, p, 10.0));
    if (s > best_score) best = p, best_score = s;
  }
  for (int i = 0; i < budget / 2; ++i) {
    const GaitParams p = perturb(rng, best, 1.0 - 0.8 * i / (budget / 2.0));
    const double s = score(run(*engine, robot, p, 10.0));
    if (s > best_score) best = p, best_score = s;
  }
  const Diagnosis d = run(*engine, robot, best, 10.0);
  return {{"terrain", terrain_text}, {"engine", to_string(engine_kind)}, {"max_torque", torque}, {"episodes", budget + 2},
          {"gait", to_json(best)}, {"result", to_json(d)}};
}

}  // namespace
}  // namespace quadevo

int main(int argc, char** argv) {
  using namespace quadevo;
  const int budget = argc > 1 ? std::atoi(argv[1]) : 300;
  nlohmann::json out = nlohmann::json::array();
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
  std::printf("%s\n", out.dump(1).c_str());
  return 0;
}
