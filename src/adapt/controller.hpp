#pragma once
// The adaptive intelligent control system (paper Section II; docs/adaptive.md):
// every library genome expanded once into its own Network and OscillatorState;
// one of them drives the robot. When the estimated condition calls for another
// entry, the controller switches:
//   - the incoming structure's oscillator state, by SwitchParams::handover:
//     shared (the default): the state (u, v) of every shared neuron is
//     carried over: neuron k of evolved joint j on leg L exists in both
//     structures (j < both joint counts, k < both neuron counts of joint j);
//     the new structure's other neurons start from their documented initial
//     state; fresh: all of them do; running: every entry's oscillator has
//     run on the same sensors since the episode began, and keeps its state;
//   - both networks run during blend_seconds and the joint targets are
//     blended, (1 - a) * old + a * new with a = smoothstep(t / blend_seconds);
//   - with stand_before_steeper_seconds, a switch to a steeper slope entry
//     first holds the stance for that long, then blends from the stance;
//     with stand_on_pitch_deg, a body pitch beyond it on a flat or rough
//     entry starts that stance at once (the pitch reflex), and a switch may
//     start while it holds; with stand_crouch_rad, every stance is crouched;
//   - with crest_hold_seconds, the hold of hold_steeper_slope gives way after
//     keeping the active slope entry that long against the estimate;
//   - no other switch starts during a stance or blend or within
//     min_hold_seconds of the last one, on top of the estimator's own
//     hysteresis.
// It is a Controller (eval/controller.hpp), so the one control loop
// (EpisodeRunner) runs it. Everything is allocated in the constructor; step()
// allocates nothing.
#include <array>
#include <vector>

#include "adapt/estimator.hpp"
#include "adapt/library.hpp"
#include "body/legs.hpp"
#include "cpg/joint_map.hpp"
#include "cpg/network.hpp"
#include "cpg/oscillator.hpp"
#include "eval/controller.hpp"

namespace quadevo {


// The entry that suits condition `c` best (docs/adaptive.md): an entry of the
// same class (for a slope: the nearest in angle, if within
// slope_tolerance_deg); else the rough entry (the generalist); else flat;
// else the slope entry nearest to 0 deg; else entry 0. `current` (or -1) is kept among slope
// entries unless another is slope_margin_deg nearer.
int select_entry(const ControllerLibrary& library, const Condition& c, int current, const SwitchParams& params);

class AdaptiveController final : public Controller {
 public:
  // `fixed_entry` >= 0 pins that entry (no switching; the estimator still
  // runs, for its accuracy). The robot gives the stance (the targets' base)
  // and the leg geometry the estimator's incline needs.
  // `rough_baselines` (one per entry, deg, or empty: the estimator's
  // default) are the entries' roughness on flat ground
  // (calibrate_flat_roughness); the active entry's sets the rough thresholds.
  AdaptiveController(const ControllerLibrary& library, const EstimatorParams& estimator,
                     const SwitchParams& switching, const Robot& robot, double control_dt,
                     int fixed_entry = -1, const std::vector<double>& rough_baselines = {});

  // Start an episode on `entry` with the estimator reset to that entry's condition.
  void reset(int entry);
  // Controller: start an episode on the start entry (set_start_entry; 0, or the fixed entry).
  void reset() override { reset(start_); }
  void set_start_entry(int entry) { start_ = entry; }

  // One control sample: update the estimator with the sensors at t_k
  // (pitch and roll in rad, foot contacts, measured joint angles), switch if
  // called for, advance the active network(s) by control_dt and write the
  // joint targets. `inputs` are the oscillator's 6 sensor inputs.
  void step(const SensorInputs& inputs, double pitch, double roll, const std::array<bool, kLegs>& contact,
            const JointAngles& measured, JointAngles& targets);
  // Controller: the same, with pitch, roll and the contacts read from `inputs`
  // (the values the oscillators get, after the reality gap).
  void step(const SensorInputs& inputs, const JointAngles& measured, JointAngles& targets) override;

  // The oracle baseline (docs/adaptive.md#baselines): step() chooses entries
  // on *truth, the ground really under the torso, which its owner keeps
  // current, instead of the estimate (null: the estimate). The estimator
  // still runs and is scored.
  void set_oracle(const Condition* truth) { oracle_ = truth; }

  // Begin a switch to `entry` now (as step() does when the estimate calls for
  // it). Ignored if it is the active entry. Public for tests.
  void begin_switch(int entry);

  int active() const { return active_; }
  int previous() const { return previous_; }  // the entry being faded out, or -1
  bool blending() const { return previous_ >= 0 || from_stance_; }  // a stance before a steeper entry counts
  bool standing() const { return stand_left_ > 0; }  // the joints hold the stance before a steeper entry
  bool reflex() const { return reflex_; }  // the stance was started by the pitch, not by a switch
  int reflex_count() const { return reflexes_; }  // pitch reflexes this episode
  int crest_timeout_count() const { return crest_timeouts_; }  // holds ended by crest_hold_seconds this episode
  const JointAngles& stand_pose() const { return stand_pose_; }  // the stance held (stand_crouch_rad applied)
  double blend_weight() const { return blend_weight_; }  // a of the current targets (1 = only the active entry)
  // Neurons integrated in the last step (both networks while blending); before
  // the first step, those of the active entry.
  int active_neurons() const;
  int switch_count() const { return switches_; }
  const ConditionEstimator& estimator() const { return estimator_; }
  const std::vector<double>& rough_baselines() const { return baselines_; }
  const ControllerLibrary& library() const { return library_; }
  const Network& network(int entry) const { return nets_[static_cast<std::size_t>(entry)]; }
  const OscillatorState& state(int entry) const { return states_[static_cast<std::size_t>(entry)]; }
  // Shared neurons of (from, to): pairs (index in from, index in to).
  const std::vector<std::pair<int, int>>& shared_neurons(int from, int to) const;

 private:
  void targets_of(int entry, JointAngles& out);
  // With crest_hold_seconds: advance held_samples_ (samples the hold alone has
  // kept the active slope entry against a gentler estimate); returns the entry
  // the estimate asks for without the hold then, or -1.
  int count_crest_hold(const Condition& estimate, int want);

  ControllerLibrary library_;  // a copy: the controller owns what it runs
  SwitchParams switching_;
  JointAngles stance_{};      // the robot's: the targets' base
  JointAngles stand_pose_{};  // held during a stance and blended from
  double dt_ = 0.01;
  int fixed_ = -1;
  int start_ = 0;
  ConditionEstimator estimator_;
  std::vector<double> baselines_;  // per entry, deg
  std::vector<Network> nets_;
  std::vector<OscillatorState> states_;
  std::vector<std::vector<std::pair<int, int>>> shared_;  // [from * n + to]
  JointSignals theta_{};
  JointAngles scratch_{};
  int active_ = 0, previous_ = -1;
  int blend_samples_ = 0, blend_done_ = 0;  // blend length and progress (samples)
  int hold_samples_ = 0, since_switch_ = 0;
  int stand_samples_ = 0, stand_left_ = 0;  // the stance before a steeper slope entry (samples)
  bool from_stance_ = false;                // the blend fades in from the stance, not an entry
  bool reflex_ = false;                     // the stance held now was started by the pitch
  double reflex_pitch_rad_ = 0.0;           // stand_on_pitch_deg; 0 = off
  SwitchParams unheld_{};                   // switching_ without hold_steeper_slope
  int crest_hold_samples_ = 0;              // crest_hold_seconds; 0 = off
  int held_samples_ = 0;                    // the hold has kept the active entry against the estimate this long
  int crest_timeouts_ = 0;
  int reflexes_ = 0;
  double blend_weight_ = 1.0;
  int switches_ = 0;
  int stepped_neurons_ = 0;  // neurons integrated in the last step
  const Condition* oracle_ = nullptr;
};

}  // namespace quadevo
