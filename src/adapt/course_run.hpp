#pragma once
// One episode of the adaptive controller (or of one library entry alone) on
// a terrain, usually a course: eval/episode.hpp's one control loop
// (EpisodeRunner) runs the AdaptiveController, and an observer of that loop
// scores the estimator. The ground truth (the segment under the torso) is
// read only by that observer, never by the controller.
#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "adapt/controller.hpp"
#include "adapt/library.hpp"
#include "eval/episode.hpp"
#include "eval/world.hpp"

namespace quadevo {

struct AdaptOptions {
  EstimatorParams estimator;
  SwitchParams switching;
  int fixed_entry = -1;  // >= 0: that entry alone for the whole episode (no switching)
  int start_entry = -1;  // entry at t = 0; -1: the one select_entry() gives for flat ground
  // The oracle baseline: entries are chosen on the true ground under the
  // torso (its segment's class and slope, from the sample before), not on the estimate.
  bool oracle = false;
  // Samples within this long after the class under the torso changed are
  // left out of the "settled" accuracy (s); < 0: the estimator's longer window + its dwell.
  double settle_seconds = -1.0;
  // Per entry, the roughness baseline (deg); empty: calibrate_flat_roughness().
  std::vector<double> rough_baselines;
};

// Each entry's roughness baseline: the 98th percentile of the estimator's
// roughness while that entry alone walks flat ground for `seconds` (in
// `world`'s robot and physics settings, on the plane), from when the windows
// are full until the end or a fall; the estimator's default baseline if
// nothing was measured. A calibration walk, done once before the episode.
std::vector<double> calibrate_flat_roughness(const World& world, const ControllerLibrary& library,
                                             const AdaptOptions& options, double seconds = 20.0);
// The same for one entry (index `entry`): it depends on that entry alone.
double calibrate_entry_roughness(const World& world, const ControllerLibrary& library, const AdaptOptions& options,
                                 int entry, double seconds = 20.0);

struct SwitchEvent {
  double time = 0.0;  // s, when the switch began
  double x = 0.0;     // m, torso x then
  int from = 0, to = 0;  // library entries
};

struct AdaptResult {
  EpisodeResult episode;  // distance, tilt, fell, ... as quadevo simulate (eqs. 9-11)
  std::vector<SwitchEvent> switches;
  // Estimator against the class of the segment under the torso (scoring only).
  std::array<std::array<int, kGroundClasses>, kGroundClasses> confusion{};  // [true][estimated] samples
  int scored = 0, correct = 0;                  // all samples
  int settled_scored = 0, settled_correct = 0;  // away from class changes
  double settle_seconds = 0.0;
  // Active neurons (integrated per step, both networks while blending).
  std::vector<double> neurons_per_second;  // mean over each whole or partial second
  double mean_neurons = 0.0;
  double fall_time = -1.0;   // s, when it fell, or -1
  int final_segment = 0;     // segment under the torso at the end
  int pitch_reflexes = 0;    // stances started by the pitch (SwitchParams::stand_on_pitch_deg)
  int crest_timeouts = 0;    // holds ended by SwitchParams::crest_hold_seconds
  std::vector<double> segment_seconds;  // time spent with the torso over each segment (s)
  std::vector<int> segment_correct, segment_scored;  // estimator per true segment

  double accuracy() const { return scored ? static_cast<double>(correct) / scored : 0.0; }
  double settled_accuracy() const { return settled_scored ? static_cast<double>(settled_correct) / settled_scored : 0.0; }
};

// Reusable per worker: builds the engine and the controller once.
class AdaptRunner {
 public:
  AdaptRunner(const World& world, const ControllerLibrary& library, const AdaptOptions& options);
  ~AdaptRunner();
  AdaptRunner(const AdaptRunner&) = delete;
  AdaptRunner& operator=(const AdaptRunner&) = delete;

  // One episode of world.episode.seconds. `trace`: one row per sample
  // (columns in docs/adaptive.md). `bodies`: every body's pose at the same
  // instants plus the last state, for the 3D replay (as EpisodeRunner::run).
  // `observers` watch too, after those recorders (e.g. the gait measures).
  AdaptResult run(Trace* trace = nullptr, BodyTrajectory* bodies = nullptr,
                  std::span<EpisodeObserver* const> observers = {});

  const AdaptiveController& controller() const;
  // The engine of the episodes (e.g. to sample the ground for a replay).
  const Engine& engine() const;
  const std::vector<double>& rough_baselines() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace quadevo
