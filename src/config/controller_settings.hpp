#pragma once
// The adaptive controller's settings, the estimator's and the switching's:
// one field list for the keys of a run config's [adapt] section (TOML) and
// for the "controller" object of a controller library (JSON,
// docs/formats.md#controller-library), which carries the settings its
// entries were tuned with (docs/adaptive.md#tuning-the-controller).
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/adapt_params.hpp"

namespace quadevo {

struct ControllerSettings {
  EstimatorParams estimator;
  SwitchParams switching;
};

template <class V>
void visit_controller_settings(EstimatorParams& e, SwitchParams& s, V& v) {
  v.real("incline_window_seconds", e.incline_window_seconds, 0.05, 60.0, "window of the mean ground incline (s)");
  v.real("rough_window_seconds", e.rough_window_seconds, 0.05, 60.0, "window of the roughness (s)");
  v.real("slope_enter_deg", e.slope_enter_deg, 0.001, 44.999, "a slope when |incline| rises to this (deg)");
  v.real("slope_exit_deg", e.slope_exit_deg, 0.0, 44.999, "no longer a slope below this (deg), at most slope_enter_deg");
  v.real("rough_enter_factor", e.rough_enter_factor, 0.001, 100.0, "rough above this times the active gait's flat-ground baseline");
  v.real("rough_exit_factor", e.rough_exit_factor, 0.001, 100.0, "no longer rough below this times the baseline, at most rough_enter_factor");
  v.real("dwell_seconds", e.dwell_seconds, 0.0, 60.0, "a new class must hold this long before it is the estimate (s)");
  v.real("rough_exit_dwell_seconds", e.rough_exit_dwell_seconds, 0.0, 60.0, "flat ground must hold this long to replace rough (s)");
  v.real("slope_from_rough_dwell_seconds", e.slope_from_rough_dwell_seconds, 0.0, 60.0,
         "a slope must hold this long to replace rough (s)");
  v.real("blend_seconds", s.blend_seconds, 0.0, 10.0, "joint-target cross-fade after a switch (s)");
  v.real("min_hold_seconds", s.min_hold_seconds, 0.0, 60.0, "no new switch sooner than this after the last one began (s)");
  v.real("slope_margin_deg", s.slope_margin_deg, 0.0, 45.0, "another slope entry must be this much nearer in angle to replace the active one (deg)");
  v.real("slope_tolerance_deg", s.slope_tolerance_deg, 0.0, 90.0, "a slope entry suits an estimated slope only within this angle (deg)");
  v.boolean("hold_steeper_slope", s.hold_steeper_slope,
            "keep the active slope entry while the estimate is a gentler slope of the same sign (over a crest)");
  v.boolean("crest_to_gentler_slope", s.crest_to_gentler_slope,
            "with hold_steeper_slope: when the estimate leaves the slope class, the next gentler slope entry takes over, not the flat or rough one");
  v.real("crest_hold_seconds", s.crest_hold_seconds, 0.0, 60.0,
         "with hold_steeper_slope: the hold gives way after keeping the active slope entry this long against an estimate that asks for a gentler one (s); 0 = never");
  v.real("stand_before_steeper_seconds", s.stand_before_steeper_seconds, 0.0, 10.0,
         "hold the stance this long at a switch to a steeper slope entry, then fade into it (s); 0 = off");
  v.real("stand_on_pitch_deg", s.stand_on_pitch_deg, 0.0, 90.0,
         "with stand_before_steeper_seconds: on a flat or rough entry, a |pitch| beyond this starts the stance at once (deg); 0 = off");
  v.real("stand_crouch_rad", s.stand_crouch_rad, 0.0, 1.0,
         "every stance flexes the robot's stance by this: hip_x and ankle + c, knee + 2c (rad)");
  v.named("handover", s.handover, parse_handover, [](Handover h) { return std::string(to_string(h)); },
          "what the incoming entry's oscillator starts from at a switch: shared (the neurons both have), fresh (its initial state) or running (every entry runs all along)");
}

// Keys removed from the controller (docs/adaptive.md#removed-keys), each with
// the value now built in. A file may keep one at that value, so that files
// written before still load; `set_otherwise` collects "key = value" for any
// other value, and the caller refuses it (throw_removed_key).
template <class V>
void visit_removed_controller_keys(V& v, std::vector<std::string>& set_otherwise) {
  v.retired("rough_floor_deg", 0.0, set_otherwise);
  v.retired("default_baseline_deg", kUncalibratedRoughBaselineDeg, set_otherwise);
  v.retired("switch_dwell_seconds", 0.0, set_otherwise);
}

// Every key, in the field list's order.
nlohmann::ordered_json controller_settings_json(const ControllerSettings& settings);
// Any subset of the keys (the rest keep the built-in defaults), each checked,
// then the whole checked as the controller checks it. Throws InputError
// naming `file` and `where`.KEY.
ControllerSettings controller_settings_from_json(const nlohmann::json& j, const std::string& file, const std::string& where);

}  // namespace quadevo
