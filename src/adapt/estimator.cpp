#include "adapt/estimator.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/files.hpp"

namespace quadevo {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
// A window's feature counts once this fraction of its samples is supported.
constexpr double kMinSupport = 0.1;

}  // namespace

std::array<double, 2> rough_thresholds(const EstimatorParams& p, double baseline) {
  // The exit as enter * exit / enter factor, the arithmetic of the committed runs (bit for bit).
  const double enter = p.rough_enter_factor * baseline;
  return {enter, enter * p.rough_exit_factor / p.rough_enter_factor};
}

Condition classify_features(const EstimatorFeatures& f, const Condition& current, const EstimatorParams& p,
                            double rough_baseline) {
  if (!f.valid) return current;
  Condition c;
  const double slope_threshold = current.cls == GroundClass::kSlope ? p.slope_exit_deg : p.slope_enter_deg;
  const auto rough = rough_thresholds(p, rough_baseline);
  const double rough_threshold = current.cls == GroundClass::kRough ? rough[1] : rough[0];
  if (std::fabs(f.incline_deg) >= slope_threshold) {
    c.cls = GroundClass::kSlope;
    c.slope_deg = f.incline_deg;
  } else if (f.roughness_deg >= rough_threshold) {
    c.cls = GroundClass::kRough;
  }
  return c;
}

FootPoint foot_in_level_frame(const Robot& r, int leg, const std::array<double, kJointsPerLeg>& a, double pitch,
                              double roll) {
  // Sagittal chain below the hip pivot (docs/robot.md, frames): a segment at
  // angle q from the downward vertical, positive forward, points along
  // (sin q, -cos q); the knee flexes the shank backward; the sole's pitch is
  // hip_x - knee + ankle (positive = toe up).
  const double hx = a[kHipX];
  const double shank = hx - a[kKnee];
  const double sole = shank + a[kAnkle];
  const double fx = is_hind(leg) ? -1.0 : 1.0;
  const double sy = is_right(leg) ? -1.0 : 1.0;
  const double abduction = sy * a[kHipY];  // hip_y turns the leg about the body x axis, outward positive
  const double cp = std::cos(pitch), sp = std::sin(pitch), cr = std::cos(roll), sr = std::sin(roll);
  FootPoint best;
  bool first = true;
  const double bottom = r.foot_offset[2] - 0.5 * r.foot_size[2];
  for (double cx : {r.foot_offset[0] - 0.5 * r.foot_size[0], r.foot_offset[0] + 0.5 * r.foot_size[0]}) {
    // Heel or toe of the sole, from the ankle, in the leg's sagittal plane.
    const double ox = cx * std::cos(sole) - bottom * std::sin(sole);
    const double oz = cx * std::sin(sole) + bottom * std::cos(sole);
    const double dx = r.thigh_length * std::sin(hx) + r.shank_length * std::sin(shank) + ox;
    const double dz = -r.thigh_length * std::cos(hx) - r.shank_length * std::cos(shank) + oz;
    // Body frame.
    const double bx = fx * r.hip_offset[0] + dx;
    const double by = sy * r.hip_offset[1] - dz * std::sin(abduction);
    const double bz = r.hip_offset[2] + dz * std::cos(abduction);
    // Level heading frame: roll about x, then pitch (nose up positive).
    const double rz = sr * by + cr * bz;
    FootPoint p{cp * bx - sp * rz, cr * by - sr * bz, sp * bx + cp * rz};
    if (first || p.z < best.z) best = p;
    first = false;
  }
  return best;
}

void ConditionEstimator::Window::init(int samples) {
  size = std::max(1, samples);
  x.assign(static_cast<std::size_t>(size), 0.0);
  ok.assign(static_cast<std::size_t>(size), 0);
  clear();
}

void ConditionEstimator::Window::clear() {
  std::fill(x.begin(), x.end(), 0.0);
  std::fill(ok.begin(), ok.end(), 0);
  count = head = 0;
  sum = sum2 = 0.0;
  n = 0;
}

void ConditionEstimator::Window::push(double value, bool supported) {
  const auto h = static_cast<std::size_t>(head);
  if (count == size) {
    if (ok[h]) {
      sum -= x[h];
      sum2 -= x[h] * x[h];
      --n;
    }
  } else {
    ++count;
  }
  x[h] = supported ? value : 0.0;
  ok[h] = supported ? 1 : 0;
  if (supported) {
    sum += value;
    sum2 += value * value;
    ++n;
  }
  head = (head + 1) % size;
  if (head == 0) {
    // Once per lap, add the sums up again (no drift over long episodes).
    sum = sum2 = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!ok[i]) continue;
      sum += x[i];
      sum2 += x[i] * x[i];
    }
  }
}

double ConditionEstimator::Window::variance() const {
  if (n < 2) return 0.0;
  const double m = sum / static_cast<double>(n);
  return std::max(0.0, sum2 / static_cast<double>(n) - m * m);
}

ConditionEstimator::ConditionEstimator(const EstimatorParams& params, const Robot& robot, double control_dt)
    : params_(params), robot_(robot) {
  validate_estimator_params(params_, "estimator");
  const int iw = static_cast<int>(std::lround(params_.incline_window_seconds / control_dt));
  const int rw = static_cast<int>(std::lround(params_.rough_window_seconds / control_dt));
  incline_mean_.init(iw);
  incline_var_.init(rw);
  bank_var_.init(rw);
  dwell_ = std::max(0, static_cast<int>(std::lround(params_.dwell_seconds / control_dt)));
  rough_exit_dwell_ = std::max(0, static_cast<int>(std::lround(params_.rough_exit_dwell_seconds / control_dt)));
  slope_from_rough_dwell_ =
      std::max(0, static_cast<int>(std::lround(params_.slope_from_rough_dwell_seconds / control_dt)));
  rough_baseline_ = kUncalibratedRoughBaselineDeg;
  reset(Condition{});
}

int ConditionEstimator::dwell_for(GroundClass next) const {
  if (estimate_.cls != GroundClass::kRough) return dwell_;
  return next == GroundClass::kSlope ? slope_from_rough_dwell_ : rough_exit_dwell_;
}

void ConditionEstimator::reset(const Condition& initial) {
  incline_mean_.clear();
  incline_var_.clear();
  bank_var_.clear();
  estimate_ = candidate_ = initial;
  candidate_run_ = 0;
  features_ = EstimatorFeatures{};
}

const Condition& ConditionEstimator::update(double pitch, double roll, const std::array<bool, kLegs>& contact,
                                            const JointAngles& angles) {
  // Mean touching-foot points of the front, hind, left and right feet.
  double fx = 0, fz = 0, hx = 0, hz = 0, ly = 0, lz = 0, ry = 0, rz = 0;
  int nf = 0, nh = 0, nl = 0, nr = 0;
  for (int leg = 0; leg < kLegs; ++leg) {
    if (!contact[static_cast<std::size_t>(leg)]) continue;
    const FootPoint p = foot_in_level_frame(robot_, leg, angles[static_cast<std::size_t>(leg)], pitch, roll);
    if (is_hind(leg)) {
      hx += p.x, hz += p.z, ++nh;
    } else {
      fx += p.x, fz += p.z, ++nf;
    }
    if (is_right(leg)) {
      ry += p.y, rz += p.z, ++nr;
    } else {
      ly += p.y, lz += p.z, ++nl;
    }
  }
  const bool has_incline = nf > 0 && nh > 0;
  const bool has_bank = nl > 0 && nr > 0;
  const double incline = has_incline ? std::atan2(fz / nf - hz / nh, fx / nf - hx / nh) * kRadToDeg : 0.0;
  const double bank = has_bank ? std::atan2(lz / nl - rz / nr, ly / nl - ry / nr) * kRadToDeg : 0.0;
  incline_mean_.push(incline, has_incline);
  incline_var_.push(incline, has_incline);
  bank_var_.push(bank, has_bank);

  features_.sample_incline_deg = incline;
  features_.sample_bank_deg = bank;
  features_.incline_deg = incline_mean_.mean();
  // A term counts only with enough supported samples behind it (a pacing
  // gait has a left and a right foot down only briefly, at the changeover).
  auto spread = [](const Window& w) {
    return static_cast<double>(w.n) >= kMinSupport * w.size ? w.variance() : 0.0;
  };
  features_.roughness_deg = std::sqrt(spread(incline_var_) + spread(bank_var_));
  features_.incline_support = static_cast<double>(incline_mean_.n) / incline_mean_.size;
  features_.bank_support = static_cast<double>(bank_var_.n) / bank_var_.size;
  features_.valid = incline_mean_.full() && incline_var_.full() && features_.incline_support >= kMinSupport &&
                    static_cast<double>(incline_var_.n) / incline_var_.size >= kMinSupport;

  // The rule, then the dwell: a new class must hold dwell_ samples in a row.
  const Condition said = classify_features(features_, estimate_, params_, rough_baseline_);
  candidate_run_ = said.cls == candidate_.cls ? candidate_run_ + 1 : 1;
  candidate_ = said;
  if (said.cls == estimate_.cls) {
    estimate_.slope_deg = said.slope_deg;  // a slope's angle follows the window
  } else if (candidate_run_ >= std::max(dwell_for(said.cls), 1)) {
    estimate_ = said;
  }
  return estimate_;
}

}  // namespace quadevo
