#include "adapt/controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "core/files.hpp"
#include "genome/expand.hpp"

namespace quadevo {

namespace {

double smoothstep01(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

int first_of(const ControllerLibrary& lib, GroundClass cls) {
  for (std::size_t i = 0; i < lib.entries.size(); ++i)
    if (lib.entries[i].condition.cls == cls) return static_cast<int>(i);
  return -1;
}

// The slope entry nearest in angle to `deg`, or -1.
int nearest_slope(const ControllerLibrary& lib, double deg) {
  int best = -1;
  double best_d = 0.0;
  for (std::size_t i = 0; i < lib.entries.size(); ++i) {
    const Condition& c = lib.entries[i].condition;
    if (c.cls != GroundClass::kSlope) continue;
    const double d = std::fabs(c.slope_deg - deg);
    if (best < 0 || d < best_d) {
      best = static_cast<int>(i);
      best_d = d;
    }
  }
  return best;
}

// The steepest slope entry gentler than slope entry `current`, of the same
// sign; -1 if there is none or `current` is no slope entry.
int next_gentler_slope(const ControllerLibrary& lib, int current) {
  const Condition& active = lib.entries[static_cast<std::size_t>(current)].condition;
  if (active.cls != GroundClass::kSlope) return -1;
  int best = -1;
  for (std::size_t i = 0; i < lib.entries.size(); ++i) {
    const Condition& e = lib.entries[i].condition;
    if (e.cls != GroundClass::kSlope || e.slope_deg * active.slope_deg <= 0.0) continue;
    if (std::fabs(e.slope_deg) >= std::fabs(active.slope_deg)) continue;
    if (best < 0 || std::fabs(e.slope_deg) > std::fabs(lib.entries[static_cast<std::size_t>(best)].condition.slope_deg))
      best = static_cast<int>(i);
  }
  return best;
}

}  // namespace

int select_entry(const ControllerLibrary& lib, const Condition& c, int current, const SwitchParams& params) {
  if (lib.entries.empty()) return -1;
  const double margin = params.slope_margin_deg;
  if (c.cls == GroundClass::kSlope) {
    const int best = nearest_slope(lib, c.slope_deg);
    const bool suits = best >= 0 && std::fabs(lib.entries[static_cast<std::size_t>(best)].condition.slope_deg -
                                              c.slope_deg) <= params.slope_tolerance_deg;
    if (params.hold_steeper_slope && current >= 0) {
      const Condition& active = lib.entries[static_cast<std::size_t>(current)].condition;
      if (active.cls == GroundClass::kSlope && active.slope_deg * c.slope_deg > 0.0) {
        // Gentler: a crest. Steeper than every entry (also a foot's
        // stretched-leg reading): the steepest climbing gait, not the generalist.
        if (std::fabs(c.slope_deg) <= std::fabs(active.slope_deg)) return current;
        if (!suits) return best;
      }
    }
    if (suits) {
      if (current >= 0 && current != best &&
          lib.entries[static_cast<std::size_t>(current)].condition.cls == GroundClass::kSlope) {
        const double dc = std::fabs(lib.entries[static_cast<std::size_t>(current)].condition.slope_deg - c.slope_deg);
        const double db = std::fabs(lib.entries[static_cast<std::size_t>(best)].condition.slope_deg - c.slope_deg);
        if (dc <= db + margin) return current;
      }
      return best;
    }
  } else {
    if (params.hold_steeper_slope && params.crest_to_gentler_slope && current >= 0) {
      // Off a slope: one step down to the next gentler slope entry, if any.
      if (const int down = next_gentler_slope(lib, current); down >= 0) return down;
    }
    if (const int same = first_of(lib, c.cls); same >= 0) return same;
  }
  // No entry for the condition: the rough entry is the generalist (it also
  // walks flat ground and gentle slopes), then flat.
  if (const int rough = first_of(lib, GroundClass::kRough); rough >= 0) return rough;
  if (const int flat = first_of(lib, GroundClass::kFlat); flat >= 0) return flat;
  if (const int slope = nearest_slope(lib, 0.0); slope >= 0) return slope;
  return 0;
}

AdaptiveController::AdaptiveController(const ControllerLibrary& library, const EstimatorParams& estimator,
                                       const SwitchParams& switching, const Robot& robot, double control_dt,
                                       int fixed_entry, const std::vector<double>& rough_baselines)
    : library_(library),
      switching_(switching),
      stance_(stance_angles(robot)),
      dt_(control_dt),
      fixed_(fixed_entry),
      estimator_(estimator, robot, control_dt) {
  validate_switch_params(switching_, "switching");
  // The crouched stance: hip_x and ankle + c, knee + 2c, within the limits.
  stand_pose_ = stance_;
  const double c = switching_.stand_crouch_rad;
  for (auto& leg : stand_pose_) {
    leg[kHipX] += c;
    leg[kKnee] += 2.0 * c;
    leg[kAnkle] += c;
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const JointLimit& lim = robot.limits[static_cast<std::size_t>(j)];
      leg[static_cast<std::size_t>(j)] = std::clamp(leg[static_cast<std::size_t>(j)], lim.lo, lim.hi);
    }
  }
  reflex_pitch_rad_ = switching_.stand_on_pitch_deg * M_PI / 180.0;
  unheld_ = switching_;
  unheld_.hold_steeper_slope = false;
  unheld_.crest_to_gentler_slope = false;
  const auto n = library_.entries.size();
  if (n == 0) throw InputError("controller library: expected at least one entry, got none");
  if (fixed_ >= static_cast<int>(n)) throw std::invalid_argument("AdaptiveController: fixed entry out of range");
  baselines_ = rough_baselines;
  if (baselines_.empty()) baselines_.assign(n, kUncalibratedRoughBaselineDeg);
  if (baselines_.size() != n) throw std::invalid_argument("AdaptiveController: one rough baseline per entry");
  nets_.reserve(n);
  states_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    nets_.push_back(expand(library_.entries[i].genome));
    states_[i].reset(nets_[i], library_.entries[i].cpg);
  }
  // Shared neurons of every ordered pair: (leg, evolved joint, k) in both.
  shared_.resize(n * n);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      auto& pairs = shared_[a * n + b];
      const Network& A = nets_[a];
      const Network& B = nets_[b];
      const int joints = std::min(A.evolved_joints, B.evolved_joints);
      for (int leg = 0; leg < kLegs; ++leg) {
        for (int j = 0; j < joints; ++j) {
          const int a0 = A.joint_begin[static_cast<std::size_t>(leg * A.evolved_joints + j)];
          const int a1 = A.joint_begin[static_cast<std::size_t>(leg * A.evolved_joints + j + 1)];
          const int b0 = B.joint_begin[static_cast<std::size_t>(leg * B.evolved_joints + j)];
          const int b1 = B.joint_begin[static_cast<std::size_t>(leg * B.evolved_joints + j + 1)];
          for (int k = 0; k < std::min(a1 - a0, b1 - b0); ++k) pairs.emplace_back(a0 + k, b0 + k);
        }
      }
    }
  }
  blend_samples_ = std::max(1, static_cast<int>(std::lround(switching_.blend_seconds / dt_)));
  hold_samples_ = static_cast<int>(std::lround(switching_.min_hold_seconds / dt_));
  stand_samples_ = static_cast<int>(std::lround(switching_.stand_before_steeper_seconds / dt_));
  crest_hold_samples_ = static_cast<int>(std::lround(switching_.crest_hold_seconds / dt_));
  start_ = fixed_ >= 0 ? fixed_ : 0;
  reset(start_);
}

const std::vector<std::pair<int, int>>& AdaptiveController::shared_neurons(int from, int to) const {
  return shared_[static_cast<std::size_t>(from) * library_.entries.size() + static_cast<std::size_t>(to)];
}

void AdaptiveController::reset(int entry) {
  active_ = entry;
  previous_ = -1;
  blend_done_ = 0;
  blend_weight_ = 1.0;
  stand_left_ = 0;
  from_stance_ = false;
  reflex_ = false;
  reflexes_ = 0;
  held_samples_ = 0;
  crest_timeouts_ = 0;
  since_switch_ = hold_samples_;  // a switch may come as soon as the estimate asks
  switches_ = 0;
  stepped_neurons_ = nets_[static_cast<std::size_t>(entry)].neuron_count();
  if (switching_.handover == Handover::kRunning && fixed_ < 0) {
    stepped_neurons_ = 0;
    for (const Network& net : nets_) stepped_neurons_ += net.neuron_count();
  }
  for (std::size_t i = 0; i < nets_.size(); ++i) states_[i].reset(nets_[i], library_.entries[i].cpg);
  estimator_.reset(library_.entries[static_cast<std::size_t>(entry)].condition);
  estimator_.set_rough_baseline(baselines_[static_cast<std::size_t>(entry)]);
}

int AdaptiveController::active_neurons() const { return stepped_neurons_; }

void AdaptiveController::begin_switch(int entry) {
  if (entry == active_) return;
  const auto to = static_cast<std::size_t>(entry);
  const auto from = static_cast<std::size_t>(active_);
  OscillatorState& dst = states_[to];
  const OscillatorState& src = states_[from];
  if (switching_.handover != Handover::kRunning) {
    // The new structure starts from its initial state (same sizes: no
    // allocation); under kShared it then takes over the shared neurons' (u, v).
    dst.reset(nets_[to], library_.entries[to].cpg);
    if (switching_.handover == Handover::kShared) {
      for (const auto& [i, k] : shared_neurons(active_, entry)) {
        const auto si = static_cast<std::size_t>(i), dk = static_cast<std::size_t>(k);
        dst.u[dk] = src.u[si];
        dst.v[dk] = src.v[si];
        dst.y[dk] = std::max(dst.u[dk], 0.0);
      }
    }
    dst.time = src.time;
  }
  // Flat and rough ground count as 0 deg.
  const auto steepness = [](const Condition& c) { return c.cls == GroundClass::kSlope ? std::fabs(c.slope_deg) : 0.0; };
  const bool steeper = steepness(library_.entries[to].condition) > steepness(library_.entries[from].condition);
  // A switch during the pitch reflex's stance: to a steeper entry the stance
  // starts again; to another, the joints fade in from the stance held.
  const bool was_standing = stand_left_ > 0;
  stand_left_ = steeper ? stand_samples_ : 0;
  from_stance_ = stand_left_ > 0 || was_standing;
  reflex_ = false;
  previous_ = from_stance_ ? -1 : active_;
  active_ = entry;
  estimator_.set_rough_baseline(baselines_[to]);
  blend_done_ = 0;
  blend_weight_ = 0.0;
  since_switch_ = 0;
  held_samples_ = 0;
  ++switches_;
}

int AdaptiveController::count_crest_hold(const Condition& estimate, int want) {
  // Only the hold against a gentler slope of the same sign counts, not its
  // answer to a reading steeper than every entry.
  const Condition& held = library_.entries[static_cast<std::size_t>(active_)].condition;
  if (want != active_ || held.cls != GroundClass::kSlope || estimate.cls != GroundClass::kSlope ||
      estimate.slope_deg * held.slope_deg <= 0.0 || std::fabs(estimate.slope_deg) >= std::fabs(held.slope_deg)) {
    held_samples_ = 0;
    return -1;
  }
  const int unheld = select_entry(library_, estimate, active_, unheld_);
  held_samples_ = unheld != active_ ? held_samples_ + 1 : 0;
  return unheld;
}

void AdaptiveController::targets_of(int entry, JointAngles& out) {
  const auto e = static_cast<std::size_t>(entry);
  joint_signals(nets_[e], states_[e], theta_);
  map_joint_targets(nets_[e], theta_, library_.entries[e].joint_map, stance_, out);
}

void AdaptiveController::step(const SensorInputs& inputs, const JointAngles& measured, JointAngles& targets) {
  std::array<bool, kLegs> contact{};
  for (int leg = 0; leg < kLegs; ++leg)
    contact[static_cast<std::size_t>(leg)] = inputs[static_cast<std::size_t>(kContact0 + leg)] > 0.5;
  step(inputs, inputs[kPitch], inputs[kRoll], contact, measured, targets);
}

void AdaptiveController::step(const SensorInputs& inputs, double pitch, double roll,
                              const std::array<bool, kLegs>& contact, const JointAngles& measured,
                              JointAngles& targets) {
  const Condition& estimated = estimator_.update(pitch, roll, contact, measured);
  // The oracle baseline chooses on the true ground; the estimator still runs, to be scored.
  const Condition& estimate = oracle_ ? *oracle_ : estimated;
  // The pitch reflex: a gait for level ground that pitches beyond the
  // threshold stops in the stance before the estimator has called the slope.
  if (reflex_pitch_rad_ > 0.0 && fixed_ < 0 && previous_ < 0 && !from_stance_ &&
      library_.entries[static_cast<std::size_t>(active_)].condition.cls != GroundClass::kSlope &&
      std::fabs(pitch) > reflex_pitch_rad_) {
    stand_left_ = stand_samples_;
    from_stance_ = true;
    reflex_ = true;
    blend_done_ = 0;
    ++reflexes_;
  }
  const bool may_switch = previous_ < 0 && (!from_stance_ || (reflex_ && stand_left_ > 0));
  const bool ready = may_switch && since_switch_ >= hold_samples_;
  // The crest's timeout counts every sample, so it needs the choice even
  // while no switch may start; without it the choice is made only when one may.
  if (fixed_ < 0 && (ready || crest_hold_samples_ > 0)) {
    const int want = select_entry(library_, estimate, active_, switching_);
    const int unheld = crest_hold_samples_ > 0 ? count_crest_hold(estimate, want) : -1;
    if (ready) {
      if (want >= 0 && want != active_) {
        begin_switch(want);
      } else if (held_samples_ >= crest_hold_samples_ && unheld >= 0 && unheld != active_) {
        const int down = switching_.crest_to_gentler_slope ? next_gentler_slope(library_, active_) : -1;
        ++crest_timeouts_;
        begin_switch(down >= 0 ? down : unheld);
      }
    }
  }
  ++since_switch_;

  const auto a = static_cast<std::size_t>(active_);
  // Under kRunning every entry's oscillator runs on the same sensors (a pinned
  // entry needs no others); otherwise the active one (not while it waits for
  // the stance to end) and, while blending, the one fading out.
  const bool all = switching_.handover == Handover::kRunning && fixed_ < 0;
  const bool standing = stand_left_ > 0;
  stepped_neurons_ = 0;
  for (std::size_t i = 0; i < nets_.size(); ++i) {
    if (!all && (i != a || standing) && static_cast<int>(i) != previous_) continue;
    oscillator_step(nets_[i], library_.entries[i].cpg, inputs, dt_, states_[i]);
    stepped_neurons_ += nets_[i].neuron_count();
  }
  if (standing) {
    if (--stand_left_ == 0) reflex_ = false;
    targets = stand_pose_;
    blend_weight_ = 0.0;
    return;
  }
  targets_of(active_, targets);
  if (previous_ >= 0 || from_stance_) {
    if (from_stance_) scratch_ = stand_pose_;
    else targets_of(previous_, scratch_);
    ++blend_done_;
    blend_weight_ = smoothstep01(static_cast<double>(blend_done_) / blend_samples_);
    for (int leg = 0; leg < kLegs; ++leg) {
      for (int j = 0; j < kJointsPerLeg; ++j) {
        const auto l = static_cast<std::size_t>(leg), jj = static_cast<std::size_t>(j);
        targets[l][jj] = (1.0 - blend_weight_) * scratch_[l][jj] + blend_weight_ * targets[l][jj];
      }
    }
    if (blend_done_ >= blend_samples_) {
      previous_ = -1;
      from_stance_ = false;
    }
  } else {
    blend_weight_ = 1.0;
  }
}

}  // namespace quadevo
