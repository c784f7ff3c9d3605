#pragma once
// The online condition estimator (docs/adaptive.md): from the robot's own
// sensors only (tilt sensor, foot contacts, joint encoders) and its own
// geometry, over sliding windows, it says whether the ground under the robot
// is flat, rough or a slope. A two-feature rule with Schmitt-trigger
// thresholds and a dwell time; nothing of the simulator's ground truth is read.
#include <array>
#include <vector>

#include "adapt/library.hpp"
#include "cpg/joint_map.hpp"
#include "cpg/network.hpp"
#include "sim/robot.hpp"

namespace quadevo {

struct EstimatorParams {
  double window_seconds = 1.0;          // sliding window of the contact asymmetry (s)
  double incline_window_seconds = 0.5;  // sliding window of the ground incline (s)
  // Ground incline (deg): body pitch + the pitch of the line from the hind
  // to the front feet that touch the ground, in the body frame (forward
  // kinematics of the measured joint angles), averaged over the samples of
  // the window with a front and a hind foot down. Enter the slope class
  // above slope_enter_deg (absolute), leave it below slope_exit_deg.
  double slope_enter_deg = 5.0;
  double slope_exit_deg = 3.5;
  // Contact asymmetry: over the window, the fraction of (sample, leg pair)
  // whose two feet disagree (one down, one up), for the leg pairing that
  // agrees best (lateral, front-back or diagonal). 0 for a symmetric gait on
  // even ground. Enter the rough class above rough_enter, leave below rough_exit.
  double rough_enter = 0.20;
  double rough_exit = 0.06;
  // A new class must be what the rule says for this long, without a break,
  // before it becomes the estimate (s).
  double dwell_seconds = 0.3;
};

// Throws InputError naming `where` and the field on a bad value.
void validate_estimator_params(const EstimatorParams& params, const std::string& where);

struct EstimatorFeatures {
  bool valid = false;          // both windows are full and the incline window has a sample
  double incline_deg = 0.0;    // ground incline over its window (deg), positive = rising along the walking direction
  double mean_pitch_deg = 0.0; // body pitch over the incline window (deg), positive = nose up (reported only)
  double incline_support = 0.0;  // fraction of the incline window's samples with a front and a hind foot down
  double asymmetry = 0.0;      // best pairing's contact disagreement, 0..1
  std::array<double, 3> pairing_asymmetry{};  // lateral (L^1), front-back (L^2), diagonal (L^3)
};

// The rule (docs/adaptive.md), pure: what the features say given the current
// estimate `current` (which picks the enter or exit threshold of each test).
//   slope  if |incline| >= (current == slope ? slope_exit : slope_enter), angle = incline
//   rough  else if asymmetry >= (current == rough ? rough_exit : rough_enter)
//   flat   otherwise
Condition classify_features(const EstimatorFeatures& features, const Condition& current, const EstimatorParams& params);

// Where a foot's sole centre is in the body frame's sagittal plane (x forward,
// z up; m), from the leg's measured angles (hip_x, knee, ankle; hip_y is
// ignored). The robot's own geometry, not the terrain's.
struct SolePoint {
  double x = 0.0, z = 0.0;
};
SolePoint sole_in_body(const Robot& robot, int leg, const std::array<double, kJointsPerLeg>& angles);

class ConditionEstimator {
 public:
  // Allocates the windows; update() allocates nothing.
  ConditionEstimator(const EstimatorParams& params, const Robot& robot, double control_dt);

  // Empty the window; the estimate becomes `initial` until the window is full.
  void reset(const Condition& initial);

  // One control sample: pitch (rad), the four foot contacts (leg order of
  // cpg/network.hpp) and the measured joint angles. Returns the estimate
  // after this sample.
  const Condition& update(double pitch, const std::array<bool, kLegs>& contact, const JointAngles& angles);

  const Condition& estimate() const { return estimate_; }
  const EstimatorFeatures& features() const { return features_; }
  // What the rule said for this sample, before the dwell.
  const Condition& candidate() const { return candidate_; }
  const EstimatorParams& params() const { return params_; }
  int window_samples() const { return window_; }

 private:
  EstimatorParams params_;
  Robot robot_;
  int window_ = 1;      // samples in the asymmetry window
  int iwindow_ = 1;     // samples in the incline window
  int dwell_ = 0;       // samples a candidate must hold
  int count_ = 0, icount_ = 0;  // samples in each window so far
  int head_ = 0, ihead_ = 0;    // next slot of each ring
  std::vector<std::array<unsigned char, 3>> mismatch_;  // ring: disagreeing pairs (0..2) per pairing
  std::vector<double> incline_, pitch_;  // incline ring: rad (0 where unsupported), body pitch (rad)
  std::vector<unsigned char> supported_;  // incline ring: 1 if the sample had a front and a hind foot down
  double incline_sum_ = 0.0, pitch_sum_ = 0.0;
  long supported_sum_ = 0;
  std::array<long, 3> mismatch_sum_{};
  Condition estimate_, candidate_;
  int candidate_run_ = 0;  // consecutive samples the candidate's class has held
  EstimatorFeatures features_;
};

}  // namespace quadevo
