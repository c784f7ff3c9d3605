#include "adapt/course_run.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>

#include "sim/engine.hpp"

namespace quadevo {

namespace {

// Scores the estimator on top of the one control loop (EpisodeRunner): at each
// sample, the class of the course segment under the torso (the ground truth,
// read only here, never by the controller) against the controller's
// estimate; also the switches and the active neurons. Its trace columns
// follow the contacts (docs/adaptive.md).
class CourseScorer final : public EpisodeObserver, public TraceColumns {
 public:
  CourseScorer(const World& world, const AdaptOptions& options, const AdaptiveController& controller, AdaptResult& out)
      : terrain_(world.terrain), dt_(world.episode.control_dt), controller_(controller), out_(out) {
    out_.settle_seconds = options.settle_seconds >= 0.0
                              ? options.settle_seconds
                              : std::max(options.estimator.incline_window_seconds, options.estimator.rough_window_seconds) +
                                    options.estimator.dwell_seconds;
    settle_ = static_cast<int>(std::lround(out_.settle_seconds / dt_));
    per_second_ = std::max(1, static_cast<int>(std::lround(1.0 / dt_)));
    // The true class of every segment, once: condition_of() builds a
    // TerrainSpec, which the loop must not.
    if (is_course(terrain_)) {
      for (const CourseSegment& seg : terrain_.course) truth_of_segment_.push_back(condition_of(seg));
    } else {
      truth_of_segment_.push_back(condition_of(terrain_));
    }
    truth_condition_ = truth_of_segment_.front();
  }
  // The ground under the torso at the last sample (the oracle baseline's choice).
  const Condition* truth() const { return &truth_condition_; }

  void begin(const Engine&, int samples) override {
    const int segments = is_course(terrain_) ? static_cast<int>(terrain_.course.size()) : 1;
    out_.segment_seconds.assign(static_cast<std::size_t>(segments), 0.0);
    out_.segment_correct.assign(static_cast<std::size_t>(segments), 0);
    out_.segment_scored.assign(static_cast<std::size_t>(segments), 0);
    out_.switches.reserve(256);
    out_.neurons_per_second.reserve(static_cast<std::size_t>(samples * dt_) + 2);
    switches_seen_ = controller_.switch_count();
    active_before_ = controller_.active();
  }

  void sample(const Engine&, const SampleView& v) override {
    if (controller_.switch_count() != switches_seen_) {
      out_.switches.push_back({v.t, v.sensors.position[0], active_before_, controller_.active()});
      switches_seen_ = controller_.switch_count();
    }
    active_before_ = controller_.active();

    segment_ = segment_at(v.sensors.position[0]);
    truth_condition_ = truth_of_segment_[static_cast<std::size_t>(segment_)];
    truth_ = truth_condition_.cls;
    const GroundClass said = controller_.estimator().estimate().cls;
    const int t = static_cast<int>(truth_), e = static_cast<int>(said);
    since_change_ = (t == last_truth_) ? since_change_ + 1 : 0;
    if (last_truth_ < 0) since_change_ = settle_;  // the start is not a change
    last_truth_ = t;
    out_.confusion[static_cast<std::size_t>(t)][static_cast<std::size_t>(e)]++;
    out_.scored++;
    out_.correct += t == e;
    if (since_change_ >= settle_) {
      out_.settled_scored++;
      out_.settled_correct += t == e;
    }
    const auto sg = static_cast<std::size_t>(segment_);
    out_.segment_seconds[sg] += dt_;
    out_.segment_scored[sg]++;
    out_.segment_correct[sg] += t == e;

    const double neurons = controller_.active_neurons();
    neuron_sum_ += neurons;
    second_sum_ += neurons;
    if (++second_count_ == per_second_) {
      out_.neurons_per_second.push_back(second_sum_ / second_count_);
      second_sum_ = 0.0;
      second_count_ = 0;
    }
  }

  void end(const Engine&, const EpisodeEnd& e) override {
    if (second_count_ > 0) out_.neurons_per_second.push_back(second_sum_ / second_count_);
    out_.mean_neurons = e.steps > 0 ? neuron_sum_ / e.steps : 0.0;
    if (e.fell) out_.fall_time = e.t;
    out_.final_segment = segment_at(e.sensors.position[0]);
    out_.pitch_reflexes = controller_.reflex_count();
    out_.crest_timeouts = controller_.crest_timeout_count();
  }

  void trace_columns(std::vector<std::string>& columns) const override {
    for (const char* c : {"true_segment", "true_class", "estimate_class", "estimate_slope_deg", "candidate_class",
                          "incline_deg", "roughness_deg", "sample_incline_deg", "sample_bank_deg", "active_entry",
                          "previous_entry", "blend", "active_neurons"}) {
      columns.push_back(c);
    }
  }

  void trace_values(std::vector<double>& row) const override {
    const ConditionEstimator& est = controller_.estimator();
    row.insert(row.end(), {static_cast<double>(segment_), static_cast<double>(truth_),
                           static_cast<double>(est.estimate().cls), est.estimate().slope_deg,
                           static_cast<double>(est.candidate().cls), est.features().incline_deg,
                           est.features().roughness_deg, est.features().sample_incline_deg,
                           est.features().sample_bank_deg, static_cast<double>(controller_.active()),
                           static_cast<double>(controller_.previous()), controller_.blend_weight(),
                           static_cast<double>(controller_.active_neurons())});
  }

 private:
  int segment_at(double x) const { return is_course(terrain_) ? course_segment_at(terrain_, x) : 0; }

  const TerrainSpec& terrain_;
  double dt_;
  const AdaptiveController& controller_;
  AdaptResult& out_;
  int settle_ = 0, per_second_ = 1;
  int switches_seen_ = 0, active_before_ = 0;
  std::vector<Condition> truth_of_segment_;
  Condition truth_condition_{};
  int segment_ = 0;
  GroundClass truth_{};
  int last_truth_ = -1, since_change_ = 0;
  double neuron_sum_ = 0.0, second_sum_ = 0.0;
  int second_count_ = 0;
};

}  // namespace

struct AdaptRunner::Impl {
  World world;
  AdaptOptions options;
  EpisodeRunner runner;  // the one control loop, and its engine
  AdaptiveController controller;

  Impl(const World& w, const ControllerLibrary& library, const AdaptOptions& o, const std::vector<double>& baselines)
      : world(w),
        options(o),
        runner(w),
        controller(library, o.estimator, o.switching, w.robot, w.episode.control_dt, o.fixed_entry, baselines) {
    controller.set_start_entry(start_entry(library));
  }

  int start_entry(const ControllerLibrary& lib) const {
    if (options.fixed_entry >= 0) return options.fixed_entry;
    if (options.start_entry >= 0) return options.start_entry;
    return select_entry(lib, Condition{}, -1, options.switching);
  }

  AdaptResult run(Trace* trace, BodyTrajectory* bodies, std::span<EpisodeObserver* const> extra) {
    AdaptResult out;
    CourseScorer scorer(world, options, controller, out);
    controller.set_oracle(options.oracle ? scorer.truth() : nullptr);
    std::optional<TraceRecorder> trace_recorder;
    std::optional<BodyRecorder> body_recorder;
    std::array<EpisodeObserver*, 8> observers{&scorer};  // the scorer first: the trace records its values
    std::size_t n = 1;
    if (trace) observers[n++] = &trace_recorder.emplace(*trace, &scorer, nullptr);
    if (bodies) observers[n++] = &body_recorder.emplace(*bodies);
    for (EpisodeObserver* o : extra) {
      if (n == observers.size()) throw std::logic_error("AdaptRunner: more than 8 observers");
      observers[n++] = o;
    }
    out.episode = runner.run(controller, std::span<EpisodeObserver* const>(observers.data(), n));
    controller.set_oracle(nullptr);  // the scorer ends with this episode
    return out;
  }
};

double calibrate_entry_roughness(const World& world, const ControllerLibrary& library, const AdaptOptions& options,
                                 int entry, double seconds) {
  World flat = world;
  flat.terrain = TerrainSpec{};
  flat.episode.seconds = seconds;
  const double dt = flat.episode.control_dt;
  const auto first = static_cast<std::size_t>(std::lround(
      (std::max(options.estimator.incline_window_seconds, options.estimator.rough_window_seconds) +
       options.estimator.dwell_seconds) / dt));  // the windows are full
  AdaptOptions o = options;
  o.fixed_entry = entry;
  o.rough_baselines.assign(library.entries.size(), kUncalibratedRoughBaselineDeg);
  AdaptRunner runner(flat, library, o);
  Trace trace;
  runner.run(&trace);
  std::size_t col = 0;
  for (std::size_t c = 0; c < trace.columns.size(); ++c)
    if (trace.columns[c] == "roughness_deg") col = c;
  std::vector<double> r;
  for (std::size_t k = first; k < trace.rows.size(); ++k) r.push_back(trace.rows[k][col]);
  if (r.empty()) return kUncalibratedRoughBaselineDeg;
  std::sort(r.begin(), r.end());
  return r[std::min(r.size() - 1, static_cast<std::size_t>(0.98 * static_cast<double>(r.size())))];
}

std::vector<double> calibrate_flat_roughness(const World& world, const ControllerLibrary& library,
                                             const AdaptOptions& options, double seconds) {
  std::vector<double> out;
  for (std::size_t i = 0; i < library.entries.size(); ++i)
    out.push_back(calibrate_entry_roughness(world, library, options, static_cast<int>(i), seconds));
  return out;
}

AdaptRunner::AdaptRunner(const World& world, const ControllerLibrary& library, const AdaptOptions& options)
    : impl_(std::make_unique<Impl>(world, library, options,
                                   options.rough_baselines.empty() ? calibrate_flat_roughness(world, library, options)
                                                                   : options.rough_baselines)) {}
AdaptRunner::~AdaptRunner() = default;

AdaptResult AdaptRunner::run(Trace* trace, BodyTrajectory* bodies, std::span<EpisodeObserver* const> observers) {
  return impl_->run(trace, bodies, observers);
}

const Engine& AdaptRunner::engine() const { return impl_->runner.engine(); }

const AdaptiveController& AdaptRunner::controller() const { return impl_->controller; }
const std::vector<double>& AdaptRunner::rough_baselines() const { return impl_->controller.rough_baselines(); }

}  // namespace quadevo
