#include "adapt/course_run.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "eval/fitness.hpp"
#include "eval/reality_gap.hpp"
#include "sim/engine.hpp"

namespace quadevo {

struct AdaptRunner::Impl {
  World world;
  AdaptOptions options;
  std::unique_ptr<Engine> engine;
  AdaptiveController controller;
  EpisodeRecord record;
  SensorReadings sensors;
  JointAngles targets{};
  JointAngles measured{};
  RealityGap gap;  // what the controller and its estimator read, and when the servos get the targets
  std::array<bool, kLegs> read_contact{};

  Impl(const World& w, const ControllerLibrary& library, const AdaptOptions& o, const std::vector<double>& baselines)
      : world(w),
        options(o),
        engine((validate_world(w, "world"), make_engine(w.robot, w.terrain, engine_settings(w.episode)))),
        controller(library, o.estimator, o.switching, w.robot, w.episode.control_dt, o.fixed_entry, baselines),
        gap(w.episode, stance_angles(w.robot)) {
    const auto n = static_cast<std::size_t>(world.episode.sample_count());
    record.pitch.reserve(n);
    record.roll.reserve(n);
  }

  int start_entry(const ControllerLibrary& lib) const {
    if (options.fixed_entry >= 0) return options.fixed_entry;
    if (options.start_entry >= 0) return options.start_entry;
    return select_entry(lib, Condition{}, -1, options.switching);
  }

  static bool finite(const SensorReadings& s) {
    return std::isfinite(s.pitch) && std::isfinite(s.roll) && std::isfinite(s.position[0]) &&
           std::isfinite(s.position[1]) && std::isfinite(s.position[2]) && std::isfinite(s.height_above_ground);
  }

  void start_trace(Trace& trace) const {
    trace.columns = {"t", "x", "y", "z", "roll", "pitch", "yaw", "wx", "wy", "wz"};
    for (int leg = 0; leg < kLegs; ++leg) trace.columns.push_back(std::string(leg_name(leg)) + ".contact");
    for (const char* c : {"true_segment", "true_class", "estimate_class", "estimate_slope_deg", "candidate_class",
                          "incline_deg", "roughness_deg", "sample_incline_deg", "sample_bank_deg", "active_entry", "previous_entry", "blend", "active_neurons"}) {
      trace.columns.push_back(c);
    }
    for (int leg = 0; leg < kLegs; ++leg) {
      for (int j = 0; j < kJointsPerLeg; ++j) {
        const std::string base = std::string(leg_name(leg)) + "." + phys_joint_name(j);
        trace.columns.push_back(base + ".target");
        trace.columns.push_back(base + ".angle");
      }
    }
    trace.rows.clear();
    trace.rows.reserve(static_cast<std::size_t>(world.episode.sample_count()));
  }

  void add_trace_row(double t, int segment, GroundClass truth, Trace& trace) {
    const SensorReadings& s = sensors;
    const ConditionEstimator& est = controller.estimator();
    std::vector<double> row;
    row.reserve(trace.columns.size());
    row.insert(row.end(), {t, s.position[0], s.position[1], s.position[2], s.roll, s.pitch, s.yaw,
                           s.angular_velocity[0], s.angular_velocity[1], s.angular_velocity[2]});
    for (bool c : s.contact) row.push_back(c ? 1.0 : 0.0);
    row.insert(row.end(), {static_cast<double>(segment), static_cast<double>(truth),
                           static_cast<double>(est.estimate().cls), est.estimate().slope_deg,
                           static_cast<double>(est.candidate().cls), est.features().incline_deg,
                           est.features().roughness_deg, est.features().sample_incline_deg,
                           est.features().sample_bank_deg, static_cast<double>(controller.active()),
                           static_cast<double>(controller.previous()), controller.blend_weight(),
                           static_cast<double>(controller.active_neurons())});
    for (int leg = 0; leg < kLegs; ++leg) {
      for (int j = 0; j < kJointsPerLeg; ++j) {
        row.push_back(targets[static_cast<std::size_t>(leg)][static_cast<std::size_t>(j)]);
        row.push_back(measured[static_cast<std::size_t>(leg)][static_cast<std::size_t>(j)]);
      }
    }
    trace.rows.push_back(std::move(row));
  }

  AdaptResult run(const ControllerLibrary& lib, Trace* trace, BodyTrajectory* bodies) {
    const EpisodeSettings& es = world.episode;
    const TerrainSpec& terrain = world.terrain;
    const int samples = es.sample_count();
    const double dt = es.control_dt;
    const double fall_height = es.fall_height * engine->stance_height();
    const double fall_tilt = es.fall_tilt_deg * M_PI / 180.0;
    const int segments = is_course(terrain) ? static_cast<int>(terrain.course.size()) : 1;

    AdaptResult out;
    out.settle_seconds = options.settle_seconds >= 0.0
                             ? options.settle_seconds
                             : std::max(options.estimator.incline_window_seconds, options.estimator.rough_window_seconds) +
                                   options.estimator.dwell_seconds;
    const int settle = static_cast<int>(std::lround(out.settle_seconds / dt));
    out.segment_seconds.assign(static_cast<std::size_t>(segments), 0.0);
    out.segment_correct.assign(static_cast<std::size_t>(segments), 0);
    out.segment_scored.assign(static_cast<std::size_t>(segments), 0);
    out.switches.reserve(256);
    out.neurons_per_second.reserve(static_cast<std::size_t>(samples * dt) + 2);

    engine->reset(es.seed);
    gap.reset(es.seed);
    controller.reset(start_entry(lib));
    engine->read_sensors(sensors);
    record.clear();
    record.control_dt = dt;
    record.episode_seconds = samples * dt;
    record.forward_start = record.forward_end = sensors.position[0];
    if (trace) start_trace(*trace);
    if (bodies) begin_body_trajectory(*engine, samples + 1, *bodies);

    const int per_second = std::max(1, static_cast<int>(std::lround(1.0 / dt)));
    double neuron_sum = 0.0, second_sum = 0.0;
    int second_count = 0;
    int last_truth = -1, since_change = 0;
    SensorInputs inputs{};
    int k = 0;
    for (; k < samples; ++k) {
      record.pitch.push_back(sensors.pitch);
      record.roll.push_back(sensors.roll);
      inputs[kPitch] = sensors.pitch;
      inputs[kRoll] = sensors.roll;
      for (int leg = 0; leg < kLegs; ++leg) {
        inputs[static_cast<std::size_t>(kContact0 + leg)] = sensors.contact[static_cast<std::size_t>(leg)] ? 1.0 : 0.0;
      }
      gap.perturb(inputs);
      for (int leg = 0; leg < kLegs; ++leg)
        read_contact[static_cast<std::size_t>(leg)] = inputs[static_cast<std::size_t>(kContact0 + leg)] > 0.5;
      const int before = controller.switch_count();
      const int from = controller.active();
      engine->read_joint_angles(measured);  // the joint encoders
      controller.step(inputs, inputs[kPitch], inputs[kRoll], read_contact, measured, targets);
      if (controller.switch_count() != before) {
        out.switches.push_back({k * dt, sensors.position[0], from, controller.active()});
      }

      // Scoring only: the class of the segment under the torso.
      const int segment = is_course(terrain) ? course_segment_at(terrain, sensors.position[0]) : 0;
      const GroundClass truth = is_course(terrain)
                                    ? condition_of(terrain.course[static_cast<std::size_t>(segment)]).cls
                                    : condition_of(terrain).cls;
      const GroundClass said = controller.estimator().estimate().cls;
      const int t = static_cast<int>(truth), e = static_cast<int>(said);
      since_change = (t == last_truth) ? since_change + 1 : 0;
      if (last_truth < 0) since_change = settle;  // the start is not a change
      last_truth = t;
      out.confusion[static_cast<std::size_t>(t)][static_cast<std::size_t>(e)]++;
      out.scored++;
      out.correct += t == e;
      if (since_change >= settle) {
        out.settled_scored++;
        out.settled_correct += t == e;
      }
      const auto sg = static_cast<std::size_t>(segment);
      out.segment_seconds[sg] += dt;
      out.segment_scored[sg]++;
      out.segment_correct[sg] += t == e;

      const double neurons = controller.active_neurons();
      neuron_sum += neurons;
      second_sum += neurons;
      if (++second_count == per_second) {
        out.neurons_per_second.push_back(second_sum / second_count);
        second_sum = 0.0;
        second_count = 0;
      }
      if (trace) add_trace_row(k * dt, segment, truth, *trace);
      if (bodies) add_body_frame(*engine, k * dt, *bodies);

      const JointAngles& sent = gap.delayed(k, targets);
      for (int s = 0; s < es.physics_substeps; ++s) engine->step(sent);
      engine->read_sensors(sensors);
      if (engine->diverged() || !finite(sensors)) {
        record.diverged = true;
        ++k;
        break;
      }
      record.forward_end = sensors.position[0];
      if (sensors.height_above_ground < fall_height || std::fabs(sensors.pitch) > fall_tilt ||
          std::fabs(sensors.roll) > fall_tilt) {
        record.fell = true;
        ++k;
        break;
      }
    }
    if (bodies && !record.diverged) add_body_frame(*engine, k * dt, *bodies);
    if (second_count > 0) out.neurons_per_second.push_back(second_sum / second_count);
    out.mean_neurons = k > 0 ? neuron_sum / k : 0.0;
    if (record.fell) out.fall_time = k * dt;
    out.final_segment = is_course(terrain) ? course_segment_at(terrain, sensors.position[0]) : 0;
    out.episode = score_episode(record, world.fitness);
    return out;
  }
};

std::vector<double> calibrate_flat_roughness(const World& world, const ControllerLibrary& library,
                                             const AdaptOptions& options, double seconds) {
  World flat = world;
  flat.terrain = TerrainSpec{};
  flat.episode.seconds = seconds;
  const double dt = flat.episode.control_dt;
  const auto first = static_cast<std::size_t>(std::lround(
      (std::max(options.estimator.incline_window_seconds, options.estimator.rough_window_seconds) +
       options.estimator.dwell_seconds) / dt));  // the windows are full
  std::vector<double> out;
  for (std::size_t i = 0; i < library.entries.size(); ++i) {
    AdaptOptions o = options;
    o.fixed_entry = static_cast<int>(i);
    o.rough_baselines.assign(library.entries.size(), options.estimator.default_baseline_deg);
    AdaptRunner runner(flat, library, o);
    Trace trace;
    runner.run(&trace);
    std::size_t col = 0;
    for (std::size_t c = 0; c < trace.columns.size(); ++c)
      if (trace.columns[c] == "roughness_deg") col = c;
    std::vector<double> r;
    for (std::size_t k = first; k < trace.rows.size(); ++k) r.push_back(trace.rows[k][col]);
    if (r.empty()) {
      out.push_back(options.estimator.default_baseline_deg);
      continue;
    }
    std::sort(r.begin(), r.end());
    out.push_back(r[std::min(r.size() - 1, static_cast<std::size_t>(0.98 * static_cast<double>(r.size())))]);
  }
  return out;
}

AdaptRunner::AdaptRunner(const World& world, const ControllerLibrary& library, const AdaptOptions& options)
    : impl_(std::make_unique<Impl>(world, library, options,
                                   options.rough_baselines.empty() ? calibrate_flat_roughness(world, library, options)
                                                                   : options.rough_baselines)) {}
AdaptRunner::~AdaptRunner() = default;

AdaptResult AdaptRunner::run(Trace* trace, BodyTrajectory* bodies) {
  // The controller keeps its own copy of the library.
  return impl_->run(impl_->controller.library(), trace, bodies);
}

const Engine& AdaptRunner::engine() const { return *impl_->engine; }

const AdaptiveController& AdaptRunner::controller() const { return impl_->controller; }
const std::vector<double>& AdaptRunner::rough_baselines() const { return impl_->controller.rough_baselines(); }

}  // namespace quadevo
