#pragma once
// The online condition estimator (docs/adaptive.md): from the robot's own
// sensors only (tilt sensor, foot contacts, joint encoders) and its own
// geometry, over sliding windows, it says whether the ground under the robot
// is flat, rough or a slope. Nothing of the simulator's ground truth is read.
//
// Every control sample, forward kinematics of the measured joint angles,
// turned by the measured pitch and roll, gives where each foot's lowest sole
// corner is in a level frame that heads with the body. From the feet that
// touch the ground:
//   ground incline  = angle of the line from the hind to the front feet (mean
//                     of each end's touching feet), when a front and a hind
//                     foot touch;
//   ground bank     = angle of the line from the right to the left feet, when
//                     a left and a right foot touch.
// Features over the windows:
//   incline   = mean ground incline over incline_window_seconds (deg);
//   roughness = sqrt(var(incline) + var(bank)) over rough_window_seconds (deg):
//               on even ground the touching feet lie in one plane whatever
//               the gait, so both angles hold still; bumps scatter them. A
//               term counts only if at least 10 % of the window supports it.
//               How still "still" is depends on the gait, so the rough
//               thresholds scale with the active gait's own roughness on flat
//               ground (its baseline, measured once: calibrate_flat_roughness).
// The rule (classify_features), with Schmitt-trigger thresholds and a dwell.
#include <array>
#include <string>
#include <vector>

#include "adapt/library.hpp"
#include "config/adapt_params.hpp"
#include "cpg/joint_map.hpp"
#include "cpg/network.hpp"
#include "sim/robot.hpp"

namespace quadevo {


struct EstimatorFeatures {
  bool valid = false;            // both windows are full and hold enough supported samples
  double incline_deg = 0.0;      // mean ground incline (deg), positive = rising ahead
  double roughness_deg = 0.0;    // sqrt(var incline + var bank) (deg)
  double incline_support = 0.0;  // fraction of the incline window with a front and a hind foot down
  double bank_support = 0.0;     // fraction of the rough window with a left and a right foot down
  double sample_incline_deg = 0.0, sample_bank_deg = 0.0;  // this sample's angles (0 when unsupported)
};

// The rule, pure: what the features say given the current estimate `current`
// (which picks each test's enter or exit threshold). Invalid features keep
// `current`.
//   slope  if |incline| >= (current == slope ? slope_exit : slope_enter), angle = incline
//   rough  else if roughness >= (current == rough ? rough_exit : rough_enter) (rough_thresholds)
//   flat   otherwise
Condition classify_features(const EstimatorFeatures& features, const Condition& current, const EstimatorParams& params,
                            double rough_baseline_deg);

// The rough thresholds for a baseline (deg): {enter, exit}.
std::array<double, 2> rough_thresholds(const EstimatorParams& params, double rough_baseline_deg);

// A foot's lowest sole corner in the level heading frame (x forward
// horizontal, y left horizontal, z up; m, from the torso centre), from the
// leg's measured joint angles and the body's pitch and roll (rad). The
// robot's own geometry and sensors, not the terrain's.
struct FootPoint {
  double x = 0.0, y = 0.0, z = 0.0;
};
FootPoint foot_in_level_frame(const Robot& robot, int leg, const std::array<double, kJointsPerLeg>& angles,
                              double pitch, double roll);

class ConditionEstimator {
 public:
  // Allocates the windows; update() allocates nothing.
  ConditionEstimator(const EstimatorParams& params, const Robot& robot, double control_dt);

  // Empty the windows; the estimate is `initial` until they are full.
  void reset(const Condition& initial);

  // The roughness baseline of the gait that walks now (deg); see EstimatorParams.
  void set_rough_baseline(double deg) { rough_baseline_ = deg; }
  double rough_baseline() const { return rough_baseline_; }

  // One control sample: pitch and roll (rad), the four foot contacts (leg
  // order of cpg/network.hpp) and the measured joint angles. Returns the
  // estimate after this sample.
  const Condition& update(double pitch, double roll, const std::array<bool, kLegs>& contact, const JointAngles& angles);

  const Condition& estimate() const { return estimate_; }
  const EstimatorFeatures& features() const { return features_; }
  const Condition& candidate() const { return candidate_; }  // what the rule said for this sample
  const EstimatorParams& params() const { return params_; }

 private:
  // A ring of samples (value, supported) with running sums of x and x^2.
  struct Window {
    std::vector<double> x;
    std::vector<unsigned char> ok;
    int size = 1, count = 0, head = 0;
    double sum = 0.0, sum2 = 0.0;
    long n = 0;  // supported samples in the window
    void init(int samples);
    void clear();
    void push(double value, bool supported);
    double mean() const { return n > 0 ? sum / static_cast<double>(n) : 0.0; }
    double variance() const;
    bool full() const { return count == size; }
  };

  int dwell_for(GroundClass next) const;  // samples a new class `next` must hold to replace the estimate

  EstimatorParams params_;
  Robot robot_;
  int dwell_ = 0, rough_exit_dwell_ = 0, slope_from_rough_dwell_ = 0;
  double rough_baseline_ = 0.7;
  Window incline_mean_;  // incline window
  Window incline_var_;   // rough window
  Window bank_var_;      // rough window
  Condition estimate_, candidate_;
  int candidate_run_ = 0;
  EstimatorFeatures features_;
};

}  // namespace quadevo
