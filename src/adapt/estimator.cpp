#include "adapt/estimator.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/files.hpp"

namespace quadevo {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// Re-add a ring's sum from scratch once per lap, so that add/subtract
// rounding cannot drift over a long episode.
double resum(const std::vector<double>& ring) {
  double s = 0.0;
  for (double x : ring) s += x;
  return s;
}

}  // namespace

void validate_estimator_params(const EstimatorParams& p, const std::string& where) {
  auto fail = [&](const std::string& field, const std::string& expected, double got) {
    throw_input_error(where, field, expected, format_double(got));
  };
  if (!(p.window_seconds >= 0.05 && p.window_seconds <= 60.0)) fail("window_seconds", "a time in [0.05, 60] s", p.window_seconds);
  if (!(p.incline_window_seconds >= 0.05 && p.incline_window_seconds <= 60.0)) {
    fail("incline_window_seconds", "a time in [0.05, 60] s", p.incline_window_seconds);
  }
  if (!(p.dwell_seconds >= 0.0 && p.dwell_seconds <= 60.0)) fail("dwell_seconds", "a time in [0, 60] s", p.dwell_seconds);
  if (!(p.slope_enter_deg > 0.0 && p.slope_enter_deg < 45.0)) fail("slope_enter_deg", "an angle in (0, 45) deg", p.slope_enter_deg);
  if (!(p.slope_exit_deg >= 0.0 && p.slope_exit_deg <= p.slope_enter_deg)) {
    fail("slope_exit_deg", "an angle in [0, slope_enter_deg] deg", p.slope_exit_deg);
  }
  if (!(p.rough_enter > 0.0 && p.rough_enter <= 1.0)) fail("rough_enter", "a fraction in (0, 1]", p.rough_enter);
  if (!(p.rough_exit >= 0.0 && p.rough_exit <= p.rough_enter)) fail("rough_exit", "a fraction in [0, rough_enter]", p.rough_exit);
}

Condition classify_features(const EstimatorFeatures& f, const Condition& current, const EstimatorParams& p) {
  Condition c;
  if (!f.valid) return current;
  const double rough_threshold = current.cls == GroundClass::kRough ? p.rough_exit : p.rough_enter;
  const double slope_threshold = current.cls == GroundClass::kSlope ? p.slope_exit_deg : p.slope_enter_deg;
  if (std::fabs(f.incline_deg) >= slope_threshold) {
    c.cls = GroundClass::kSlope;
    c.slope_deg = f.incline_deg;
  } else if (f.asymmetry >= rough_threshold) {
    c.cls = GroundClass::kRough;
  }
  return c;
}

SolePoint sole_in_body(const Robot& r, int leg, const std::array<double, kJointsPerLeg>& a) {
  // Sagittal chain (docs/robot.md, frames): a segment at angle q from the
  // downward vertical, positive forward, points along (sin q, -cos q).
  const double hx = a[kHipX];
  const double shank = hx - a[kKnee];          // the knee flexes the shank backward
  const double sole = shank + a[kAnkle];       // sole pitch = hip_x - knee + ankle
  const double fx = is_hind(leg) ? -1.0 : 1.0;
  SolePoint p;
  p.x = fx * r.hip_offset[0] + r.thigh_length * std::sin(hx) + r.shank_length * std::sin(shank);
  p.z = r.hip_offset[2] - r.thigh_length * std::cos(hx) - r.shank_length * std::cos(shank);
  // The sole's centre: the foot box's offset from the ankle plus half its height, rotated by the sole pitch.
  const double ox = r.foot_offset[0], oz = r.foot_offset[2] - 0.5 * r.foot_size[2];
  p.x += ox * std::cos(sole) - oz * std::sin(sole);
  p.z += ox * std::sin(sole) + oz * std::cos(sole);
  return p;
}

ConditionEstimator::ConditionEstimator(const EstimatorParams& params, const Robot& robot, double control_dt)
    : params_(params), robot_(robot) {
  validate_estimator_params(params_, "estimator");
  window_ = std::max(1, static_cast<int>(std::lround(params_.window_seconds / control_dt)));
  iwindow_ = std::max(1, static_cast<int>(std::lround(params_.incline_window_seconds / control_dt)));
  dwell_ = std::max(0, static_cast<int>(std::lround(params_.dwell_seconds / control_dt)));
  mismatch_.assign(static_cast<std::size_t>(window_), {0, 0, 0});
  incline_.assign(static_cast<std::size_t>(iwindow_), 0.0);
  pitch_.assign(static_cast<std::size_t>(iwindow_), 0.0);
  supported_.assign(static_cast<std::size_t>(iwindow_), 0);
  reset(Condition{});
}

void ConditionEstimator::reset(const Condition& initial) {
  count_ = head_ = icount_ = ihead_ = 0;
  std::fill(mismatch_.begin(), mismatch_.end(), std::array<unsigned char, 3>{0, 0, 0});
  std::fill(incline_.begin(), incline_.end(), 0.0);
  std::fill(pitch_.begin(), pitch_.end(), 0.0);
  std::fill(supported_.begin(), supported_.end(), 0);
  incline_sum_ = pitch_sum_ = 0.0;
  supported_sum_ = 0;
  mismatch_sum_.fill(0);
  estimate_ = candidate_ = initial;
  candidate_run_ = 0;
  features_ = EstimatorFeatures{};
}

const Condition& ConditionEstimator::update(double pitch, const std::array<bool, kLegs>& contact,
                                            const JointAngles& angles) {
  // Contact asymmetry: disagreeing leg pairs of each pairing, lateral
  // (0,1)(2,3), front-back (0,2)(1,3), diagonal (0,3)(1,2).
  const std::array<unsigned char, 3> m = {
      static_cast<unsigned char>((contact[0] != contact[1]) + (contact[2] != contact[3])),
      static_cast<unsigned char>((contact[0] != contact[2]) + (contact[1] != contact[3])),
      static_cast<unsigned char>((contact[0] != contact[3]) + (contact[1] != contact[2]))};
  const auto h = static_cast<std::size_t>(head_);
  if (count_ == window_) {
    for (std::size_t i = 0; i < 3; ++i) mismatch_sum_[i] -= mismatch_[h][i];
  } else {
    ++count_;
  }
  mismatch_[h] = m;
  for (std::size_t i = 0; i < 3; ++i) mismatch_sum_[i] += m[i];
  head_ = (head_ + 1) % window_;

  // Ground incline: body pitch + pitch of the hind-to-front line through the
  // soles that touch the ground (mean of each end's touching feet).
  double fx = 0.0, fz = 0.0, hx = 0.0, hz = 0.0;
  int nf = 0, nh = 0;
  for (int leg = 0; leg < kLegs; ++leg) {
    if (!contact[static_cast<std::size_t>(leg)]) continue;
    const SolePoint p = sole_in_body(robot_, leg, angles[static_cast<std::size_t>(leg)]);
    if (is_hind(leg)) {
      hx += p.x, hz += p.z, ++nh;
    } else {
      fx += p.x, fz += p.z, ++nf;
    }
  }
  const bool supported = nf > 0 && nh > 0;
  const double incline = supported ? pitch + std::atan2(fz / nf - hz / nh, fx / nf - hx / nh) : 0.0;
  const auto ih = static_cast<std::size_t>(ihead_);
  if (icount_ == iwindow_) {
    incline_sum_ -= incline_[ih];
    pitch_sum_ -= pitch_[ih];
    supported_sum_ -= supported_[ih];
  } else {
    ++icount_;
  }
  incline_[ih] = incline;
  pitch_[ih] = pitch;
  supported_[ih] = supported ? 1 : 0;
  incline_sum_ += incline;
  pitch_sum_ += pitch;
  supported_sum_ += supported ? 1 : 0;
  ihead_ = (ihead_ + 1) % iwindow_;
  if (ihead_ == 0) {
    incline_sum_ = resum(incline_);
    pitch_sum_ = resum(pitch_);
  }

  features_.valid = count_ == window_ && icount_ == iwindow_ && supported_sum_ > 0;
  features_.incline_deg = supported_sum_ > 0 ? incline_sum_ / static_cast<double>(supported_sum_) * kRadToDeg : 0.0;
  features_.mean_pitch_deg = pitch_sum_ / icount_ * kRadToDeg;
  features_.incline_support = static_cast<double>(supported_sum_) / icount_;
  double best = 1.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double a = static_cast<double>(mismatch_sum_[i]) / (2.0 * count_);
    features_.pairing_asymmetry[i] = a;
    best = std::min(best, a);
  }
  features_.asymmetry = best;

  // The rule, then the dwell: a new class must hold dwell_ samples in a row.
  const Condition said = classify_features(features_, estimate_, params_);
  if (said.cls == candidate_.cls) {
    ++candidate_run_;
  } else {
    candidate_run_ = 1;
  }
  candidate_ = said;
  if (said.cls == estimate_.cls) {
    estimate_.slope_deg = said.slope_deg;  // a slope's angle follows the window
  } else if (candidate_run_ >= std::max(dwell_, 1)) {
    estimate_ = said;
  }
  return estimate_;
}

}  // namespace quadevo
