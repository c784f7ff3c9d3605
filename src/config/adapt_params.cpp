#include "config/adapt_params.hpp"

#include "core/error.hpp"
#include "core/files.hpp"

namespace quadevo {

void validate_estimator_params(const EstimatorParams& p, const std::string& where) {
  auto fail = [&](const std::string& field, const std::string& expected, double got) {
    throw_input_error(where, field, expected, format_double(got));
  };
  if (!(p.incline_window_seconds >= 0.05 && p.incline_window_seconds <= 60.0)) {
    fail("incline_window_seconds", "a time in [0.05, 60] s", p.incline_window_seconds);
  }
  if (!(p.rough_window_seconds >= 0.05 && p.rough_window_seconds <= 60.0)) {
    fail("rough_window_seconds", "a time in [0.05, 60] s", p.rough_window_seconds);
  }
  if (!(p.dwell_seconds >= 0.0 && p.dwell_seconds <= 60.0)) fail("dwell_seconds", "a time in [0, 60] s", p.dwell_seconds);
  if (!(p.rough_exit_dwell_seconds >= 0.0 && p.rough_exit_dwell_seconds <= 60.0)) {
    fail("rough_exit_dwell_seconds", "a time in [0, 60] s", p.rough_exit_dwell_seconds);
  }
  if (!(p.slope_from_rough_dwell_seconds >= 0.0 && p.slope_from_rough_dwell_seconds <= 60.0)) {
    fail("slope_from_rough_dwell_seconds", "a time in [0, 60] s", p.slope_from_rough_dwell_seconds);
  }
  if (!(p.slope_enter_deg > 0.0 && p.slope_enter_deg < 45.0)) fail("slope_enter_deg", "an angle in (0, 45) deg", p.slope_enter_deg);
  if (!(p.slope_exit_deg >= 0.0 && p.slope_exit_deg <= p.slope_enter_deg)) {
    fail("slope_exit_deg", "an angle in [0, slope_enter_deg] deg", p.slope_exit_deg);
  }
  if (!(p.rough_enter_factor > 0.0 && p.rough_enter_factor <= 100.0)) {
    fail("rough_enter_factor", "a factor in (0, 100]", p.rough_enter_factor);
  }
  if (!(p.rough_exit_factor > 0.0 && p.rough_exit_factor <= p.rough_enter_factor)) {
    fail("rough_exit_factor", "a factor in (0, rough_enter_factor]", p.rough_exit_factor);
  }
}

void throw_removed_key(const std::string& file, const std::string& prefix, const std::string& key_equals_value) {
  const std::string key = key_equals_value.substr(0, key_equals_value.find(' '));
  throw_input_error(file, prefix + key,
                    "no such key: it was removed from the controller (docs/adaptive.md#removed-keys); a file from before "
                    "may keep it only at the value now built in",
                    key_equals_value);
}

void check_removed_adapt_keys(const AdaptEpisodeParams& params, const std::string& file) {
  if (!params.removed_keys_set.empty()) throw_removed_key(file, "adapt.", params.removed_keys_set.front());
}

const char* to_string(Handover handover) {
  switch (handover) {
    case Handover::kShared: return "shared";
    case Handover::kFresh: return "fresh";
    case Handover::kRunning: return "running";
  }
  return "?";
}

Handover parse_handover(const std::string& text, const std::string& where) {
  if (text == "shared") return Handover::kShared;
  if (text == "fresh") return Handover::kFresh;
  if (text == "running") return Handover::kRunning;
  throw_input_error(where, "", "shared, fresh or running", "'" + text + "'");
}

void validate_switch_params(const SwitchParams& p, const std::string& where) {
  auto fail = [&](const std::string& field, const std::string& expected, double got) {
    throw_input_error(where, field, expected, format_double(got));
  };
  if (!(p.blend_seconds >= 0.0 && p.blend_seconds <= 10.0)) fail("blend_seconds", "a time in [0, 10] s", p.blend_seconds);
  if (!(p.min_hold_seconds >= 0.0 && p.min_hold_seconds <= 60.0)) {
    fail("min_hold_seconds", "a time in [0, 60] s", p.min_hold_seconds);
  }
  if (!(p.slope_margin_deg >= 0.0 && p.slope_margin_deg <= 45.0)) {
    fail("slope_margin_deg", "an angle in [0, 45] deg", p.slope_margin_deg);
  }
  if (!(p.slope_tolerance_deg >= 0.0 && p.slope_tolerance_deg <= 90.0)) {
    fail("slope_tolerance_deg", "an angle in [0, 90] deg", p.slope_tolerance_deg);
  }
  if (p.crest_to_gentler_slope && !p.hold_steeper_slope) {
    throw_input_error(where, "crest_to_gentler_slope", "false without hold_steeper_slope (--hold-steeper)", "true");
  }
  if (!(p.crest_hold_seconds >= 0.0 && p.crest_hold_seconds <= 60.0)) {
    fail("crest_hold_seconds", "a time in [0, 60] s", p.crest_hold_seconds);
  }
  if (p.crest_hold_seconds > 0.0 && !p.hold_steeper_slope) {
    throw_input_error(where, "crest_hold_seconds", "0 without hold_steeper_slope (--hold-steeper), the hold it ends",
                      format_double(p.crest_hold_seconds));
  }
  if (!(p.stand_before_steeper_seconds >= 0.0 && p.stand_before_steeper_seconds <= 10.0)) {
    fail("stand_before_steeper_seconds", "a time in [0, 10] s", p.stand_before_steeper_seconds);
  }
  if (!(p.stand_on_pitch_deg >= 0.0 && p.stand_on_pitch_deg <= 90.0)) {
    fail("stand_on_pitch_deg", "an angle in [0, 90] deg", p.stand_on_pitch_deg);
  }
  if (p.stand_on_pitch_deg > 0.0 && !(p.stand_before_steeper_seconds > 0.0)) {
    throw_input_error(where, "stand_on_pitch_deg", "0 without stand_before_steeper_seconds (--stand-before-steeper), the stance it starts",
                      format_double(p.stand_on_pitch_deg));
  }
  if (!(p.stand_crouch_rad >= 0.0 && p.stand_crouch_rad <= 1.0)) {
    fail("stand_crouch_rad", "an angle in [0, 1] rad", p.stand_crouch_rad);
  }
}

}  // namespace quadevo
