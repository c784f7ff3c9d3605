#pragma once
// The adaptive controller's settings (docs/adaptive.md): the estimator's and
// the switching's, and the [adapt] section of a run config, which scores
// every candidate as one entry of a controller library inside the adaptive
// loop (docs/adaptive.md#evolving-an-entry-in-the-loop). They live here, below
// adapt/, so that the run config can carry them.
#include <string>
#include <vector>

namespace quadevo {

// The roughness baseline of a gait that was not calibrated on flat ground (deg).
constexpr double kUncalibratedRoughBaselineDeg = 0.7;

struct EstimatorParams {
  double incline_window_seconds = 1.0;  // window of the mean incline (s)
  double rough_window_seconds = 2.0;    // window of the roughness (s)
  // Slope when |incline| rises to slope_enter_deg; no longer below slope_exit_deg.
  double slope_enter_deg = 3.5;
  double slope_exit_deg = 2.5;
  // Rough when the roughness rises to rough_enter = rough_enter_factor *
  // baseline; no longer below rough_exit = rough_exit_factor * baseline. The
  // baseline is the active gait's 98th percentile of roughness on flat ground
  // (kUncalibratedRoughBaselineDeg for a gait that was not calibrated).
  double rough_enter_factor = 1.4;
  double rough_exit_factor = 1.1;
  // A new class must be what the rule says for this long, without a break,
  // before it becomes the estimate (s); leaving the rough class for flat
  // ground takes rough_exit_dwell_seconds instead (taking rough ground for
  // even ground risks a fall, the other way round only costs speed).
  double dwell_seconds = 0.3;
  double rough_exit_dwell_seconds = 2.0;
  // Leaving rough for a slope takes this long instead (s): missing a steep
  // slope risks a fall too, as the foot of one knocks a fast rough-ground
  // gait over within a second (docs/adaptive.md#crests). The default keeps
  // rough_exit_dwell_seconds' 2 s.
  double slope_from_rough_dwell_seconds = 2.0;
};

// Throws InputError naming `where` and the field on a bad value.
void validate_estimator_params(const EstimatorParams& params, const std::string& where);

// What the incoming entry's oscillator starts from at a switch
// (docs/adaptive.md#the-handover-state):
//   kShared  (u, v) of every neuron both structures have at the same place
//            (leg, joint, index) is carried over, the rest start from the
//            initial state; every run before this option;
//   kFresh   the incoming entry starts from its initial state, as it did at
//            the start of the episodes it was evolved in;
//   kRunning every entry's oscillator runs all episode long on the same
//            sensors, so the incoming one takes over in its own rhythm,
//            entrained by the body it is about to drive.
enum class Handover { kShared, kFresh, kRunning };
const char* to_string(Handover handover);
// Throws InputError naming `where` unless `text` is shared, fresh or running.
Handover parse_handover(const std::string& text, const std::string& where);

struct SwitchParams {
  double blend_seconds = 0.5;     // joint-target cross-fade after a switch (s)
  double min_hold_seconds = 1.0;  // no new switch sooner than this after the last one began (s)
  double slope_margin_deg = 2.0;  // another slope entry must be this much nearer in angle to replace the active one
  double slope_tolerance_deg = 5.0;  // a slope entry suits an estimated slope only within this angle
  // Over a crest the estimated incline falls through every angle between the
  // slope's and 0 while the hind legs still stand on the slope; a gentler
  // gait chosen then slides back and falls (docs/adaptive.md#crests). If set,
  // an active slope entry stays while the estimate is a gentler slope of the
  // same sign, and gives way only when the estimate leaves the slope class
  // or asks for a steeper entry; a slope steeper than every entry then takes
  // the nearest (steepest) entry instead of the generalist.
  bool hold_steeper_slope = false;
  // Over a crest, with hold_steeper_slope: when the estimate leaves the slope
  // class, the next gentler slope entry of the same sign takes over (one step
  // down per switch) instead of the flat or rough one. A slope gait hands the
  // crest to a gentler slope gait, which walks level ground better than a
  // steep one and stands on the slope better than a level one.
  bool crest_to_gentler_slope = false;
  // With hold_steeper_slope: the hold gives way when it has kept the active
  // slope entry against an estimate that asks for a gentler one for this long
  // (s) without a break; then, with crest_to_gentler_slope, the next gentler
  // slope entry takes over, otherwise the entry the estimate asks for. A
  // climbing gait that stalls on the crest, its hind feet on the slope and
  // the estimate a gentle slope, otherwise stands there until the episode
  // ends (docs/adaptive.md#crests). 0 = off: the hold never times out.
  double crest_hold_seconds = 0.0;
  // At a switch to a slope entry steeper than the active one (flat and rough
  // count as 0 deg), the joints hold the stance for this long (s) before the
  // incoming entry fades in from it; its oscillator waits too (under fresh it
  // starts from its initial state at the end of the stance; under running it
  // runs on). A gait that reaches the foot at speed then hands over a robot
  // that has stopped, as the steep gaits were evolved from. 0 = off.
  double stand_before_steeper_seconds = 0.0;
  // With stand_before_steeper_seconds: while a flat or rough entry is active,
  // a body pitch beyond this (|pitch|, deg) starts that stance at once, before
  // the estimator has called the slope; a switch may start while it holds (a
  // switch to a steeper entry restarts it). The gait that walks onto a steep
  // slope rears up on its hind legs within the incline window and the dwell,
  // and a stance begun after that comes too late (docs/adaptive.md#the-pitch-reflex). 0 = off.
  double stand_on_pitch_deg = 0.0;
  // Every stance (of the two options above) is the robot's stance flexed by
  // this much (rad): hip_x and ankle + c, knee + 2c (with equal thigh and
  // shank the foot stays under the hip and the sole's pitch is kept; the
  // hips come lower, and so the centre of mass), within the joint limits.
  // The search sets it to 0, but two committed 20 deg entries were evolved
  // in the loop with 0.2 and fall without it (docs/adaptive.md#removed-keys).
  double stand_crouch_rad = 0.0;
  Handover handover = Handover::kShared;
};
void validate_switch_params(const SwitchParams& params, const std::string& where);

// The run config's [adapt] section. With a library, an episode is not the
// genome alone in the world: the adaptive controller walks the world with the
// library in which the genome is the entry labelled `entry` (replacing an
// entry of that label, or added to the library).
struct AdaptEpisodeParams {
  std::string library;  // controller library JSON; "" = plain episodes (the genome alone)
  std::string entry;    // the candidate's label, a terrain spec without a course, e.g. "slope:20"
  // More worlds: the candidate walks world.terrain and then each of these
  // terrains (the same robot and settings), and scores the mean of the
  // episodes (adapt/entry_episode.hpp). One terrain seed is too few to evolve
  // a handover on (docs/results.md#on-the-courses-with-the-adaptive-controller).
  std::vector<std::string> extra_terrains;
  // How the episodes combine into one score: "mean" (their mean fitness) or
  // "crossed" (opt-in: the courses not crossed count first, then the mean;
  // adapt/entry_episode.hpp). Under the mean, a fall on one course in three
  // costs more than any crossing gains, so the search settles on standing at
  // the foot (docs/results.md#on-the-courses-with-the-adaptive-controller).
  std::string score = "mean";
  EstimatorParams estimator;
  SwitchParams switching;
  // Removed keys (docs/adaptive.md#removed-keys) that a file set to another
  // value than the one now built in, "key = value" each. A plain run ignores
  // [adapt]'s controller keys, so its config loads; a controller that would
  // use them refuses (check_removed_adapt_keys).
  std::vector<std::string> removed_keys_set;
};

// Throws InputError naming `file` and the first of removed_keys_set, if any:
// for configs whose [adapt] settings drive a controller.
void check_removed_adapt_keys(const AdaptEpisodeParams& params, const std::string& file);
// The InputError for a removed key set to another value than the one now
// built in: names `file` and `prefix` + the key of "key = value".
[[noreturn]] void throw_removed_key(const std::string& file, const std::string& prefix, const std::string& key_equals_value);

}  // namespace quadevo
