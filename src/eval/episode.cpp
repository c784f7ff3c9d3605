#include "eval/episode.hpp"

#include <cmath>

#include "core/files.hpp"
#include "cpg/joint_map.hpp"
#include "cpg/oscillator.hpp"
#include "eval/fitness.hpp"
#include "eval/reality_gap.hpp"
#include "sim/engine.hpp"

namespace quadevo {

std::string Trace::to_csv() const {
  std::string out;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) out += ',';
    out += columns[i];
  }
  out += '\n';
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out += ',';
      out += format_double(row[i]);
    }
    out += '\n';
  }
  return out;
}

struct EpisodeRunner::Impl {
  World world;
  std::unique_ptr<Engine> engine;
  // Per-episode scratch, sized once.
  OscillatorState oscillator;
  EpisodeRecord record;
  JointAngles stance{};
  JointAngles targets{};
  JointAngles measured{};
  JointSignals theta{};
  SensorReadings sensors;
  RealityGap gap;

  explicit Impl(const World& w)
      : world((validate_world(w, "world"), w)), stance(stance_angles(w.robot)), gap(w.episode, stance_angles(w.robot)) {
    engine = make_engine(world.robot, world.terrain, engine_settings(world.episode));
    const auto n = static_cast<std::size_t>(world.episode.sample_count());
    record.pitch.reserve(n);
    record.roll.reserve(n);
  }

  void start_trace(const Network& net, Trace& trace) const {
    trace.columns = {"t", "x", "y", "z", "roll", "pitch", "yaw", "wx", "wy", "wz"};
    for (int leg = 0; leg < kLegs; ++leg) trace.columns.push_back(std::string(leg_name(leg)) + ".contact");
    for (int leg = 0; leg < kLegs; ++leg) {
      for (int j = 0; j < kJointsPerLeg; ++j) {
        const std::string base = std::string(leg_name(leg)) + "." + phys_joint_name(j);
        trace.columns.push_back(base + ".target");
        trace.columns.push_back(base + ".angle");
      }
    }
    for (int i = 0; i < net.neuron_count(); ++i) trace.columns.push_back(net.neuron_name(i) + ".y");
    trace.rows.clear();
    trace.rows.reserve(static_cast<std::size_t>(world.episode.sample_count()));
  }

  void add_trace_row(double t, Trace& trace) {
    engine->read_joint_angles(measured);
    std::vector<double> row;
    row.reserve(trace.columns.size());
    const SensorReadings& s = sensors;
    row.insert(row.end(), {t, s.position[0], s.position[1], s.position[2], s.roll, s.pitch, s.yaw,
                           s.angular_velocity[0], s.angular_velocity[1], s.angular_velocity[2]});
    for (bool c : s.contact) row.push_back(c ? 1.0 : 0.0);
    for (int leg = 0; leg < kLegs; ++leg) {
      for (int j = 0; j < kJointsPerLeg; ++j) {
        row.push_back(targets[static_cast<std::size_t>(leg)][static_cast<std::size_t>(j)]);
        row.push_back(measured[static_cast<std::size_t>(leg)][static_cast<std::size_t>(j)]);
      }
    }
    row.insert(row.end(), oscillator.y.begin(), oscillator.y.end());
    trace.rows.push_back(std::move(row));
  }

  static bool finite(const SensorReadings& s) {
    return std::isfinite(s.pitch) && std::isfinite(s.roll) && std::isfinite(s.position[0]) &&
           std::isfinite(s.position[1]) && std::isfinite(s.position[2]) && std::isfinite(s.height_above_ground);
  }

  EpisodeResult run(const Network& net, Trace* trace, BodyTrajectory* bodies) {
    const EpisodeSettings& es = world.episode;
    const int samples = es.sample_count();
    const double dt = es.control_dt;
    const double fall_height = es.fall_height * engine->stance_height();
    const double fall_tilt = es.fall_tilt_deg * M_PI / 180.0;

    engine->reset(es.seed);
    oscillator.reset(net, world.cpg);
    engine->read_sensors(sensors);
    record.clear();
    record.control_dt = dt;
    record.episode_seconds = samples * dt;
    record.forward_start = record.forward_end = sensors.position[0];
    if (trace) start_trace(net, *trace);
    if (bodies) begin_body_trajectory(*engine, samples + 1, *bodies);
    int steps_done = 0;

    gap.reset(es.seed);
    SensorInputs inputs{};
    for (int k = 0; k < samples; ++k) {
      record.pitch.push_back(sensors.pitch);
      record.roll.push_back(sensors.roll);

      // Sensors (held over the sample) -> oscillator -> eq. 4 -> eqs. 5-8.
      inputs[kPitch] = sensors.pitch;
      inputs[kRoll] = sensors.roll;
      for (int leg = 0; leg < kLegs; ++leg) {
        inputs[static_cast<std::size_t>(kContact0 + leg)] = sensors.contact[static_cast<std::size_t>(leg)] ? 1.0 : 0.0;
      }
      gap.perturb(inputs);
      oscillator_step(net, world.cpg, inputs, dt, oscillator);
      joint_signals(net, oscillator, theta);
      map_joint_targets(net, theta, world.joint_map, stance, targets);
      if (trace) add_trace_row(k * dt, *trace);
      if (bodies) add_body_frame(*engine, k * dt, *bodies);

      const JointAngles& sent = gap.delayed(k, targets);
      for (int s = 0; s < es.physics_substeps; ++s) engine->step(sent);
      engine->read_sensors(sensors);
      steps_done = k + 1;
      if (engine->diverged() || !finite(sensors)) {
        record.diverged = true;
        break;
      }
      record.forward_end = sensors.position[0];
      if (sensors.height_above_ground < fall_height || std::fabs(sensors.pitch) > fall_tilt ||
          std::fabs(sensors.roll) > fall_tilt) {
        record.fell = true;
        break;
      }
    }
    if (bodies && !record.diverged) add_body_frame(*engine, steps_done * dt, *bodies);
    // A diverged engine rebuilds itself at the next reset (sim/engine.hpp).
    EpisodeResult result = score_episode(record, world.fitness);
    result.network_bounded = oscillator.bounded;
    return result;
  }
};

EpisodeRunner::EpisodeRunner(const World& world) : impl_(std::make_unique<Impl>(world)) {}
EpisodeRunner::~EpisodeRunner() = default;

EpisodeResult EpisodeRunner::run(const Network& net, Trace* trace) { return impl_->run(net, trace, nullptr); }

void begin_body_trajectory(const Engine& engine, int frames, BodyTrajectory& trajectory) {
  trajectory.bodies = engine.describe_bodies();
  trajectory.times.clear();
  trajectory.poses.clear();
  trajectory.times.reserve(static_cast<std::size_t>(frames));
  trajectory.poses.reserve(static_cast<std::size_t>(frames));
}

void add_body_frame(const Engine& engine, double t, BodyTrajectory& trajectory) {
  trajectory.times.push_back(t);
  trajectory.poses.emplace_back();
  engine.read_body_poses(trajectory.poses.back());
}

EpisodeResult EpisodeRunner::run(const Network& net, Trace* trace, BodyTrajectory* bodies) {
  return impl_->run(net, trace, bodies);
}

const Engine& EpisodeRunner::engine() const { return *impl_->engine; }

}  // namespace quadevo
