// Switching between library structures (adapt/controller.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "adapt/controller.hpp"
#include "adapt/course_run.hpp"
#include "common/counting_allocator.hpp"
#include "adapt_test_util.hpp"
#include "genome/expand.hpp"
#include "genome/ops.hpp"

using namespace quadevo;
using quadevo::test::entry;
using quadevo::test::shaped_genome;


namespace {

constexpr double kDt = 0.01;

// Entry 0 "flat": 2 joints of 2 and 1 neurons; entry 1 "rough": 3 joints of
// 1, 2, 2 neurons (a different structure: hip_y activated, knee neuron added,
// a hip_x neuron removed), and the shared hip_x neuron's operator inverted,
// so that the same carried state gives a very different hip_x target.
ControllerLibrary two_structures() {
  ControllerLibrary lib;
  lib.entries.push_back(entry("flat", shaped_genome({2, 1})));
  lib.entries.push_back(entry("rough", shaped_genome({1, 2, 2}, 2.5, -1)));
  // Slow oscillators (tau 0.25 s, tau' 0.5 s): smooth targets, so that a jump stands out.
  for (LibraryEntry& e : lib.entries) {
    e.cpg.tau = 0.25;
    e.cpg.tau_adapt = 0.5;
  }
  return lib;
}

// The same two structures with entry 1 a 20 deg slope entry, so that a
// switch to it is a switch to a steeper one (and may stand first).
ControllerLibrary level_and_steep() {
  ControllerLibrary lib = two_structures();
  const CpgParams cpg = lib.entries[1].cpg;
  lib.entries[1] = entry("slope:20", lib.entries[1].genome);
  lib.entries[1].cpg = cpg;
  return lib;
}

// Sensors of level ground with every foot down: the estimator says flat.
struct Level {
  SensorInputs inputs{0.0, 0.0, 1.0, 1.0, 1.0, 1.0};
  std::array<bool, kLegs> contact{true, true, true, true};
  JointAngles angles = stance_angles(default_robot());
};

double max_abs_diff(const JointAngles& a, const JointAngles& b) {
  double m = 0.0;
  for (int l = 0; l < kLegs; ++l)
    for (int j = 0; j < kJointsPerLeg; ++j)
      m = std::max(m, std::fabs(a[static_cast<std::size_t>(l)][static_cast<std::size_t>(j)] -
                                b[static_cast<std::size_t>(l)][static_cast<std::size_t>(j)]));
  return m;
}

// Largest per-step target change of an entry running alone for `steps`.
double own_max_step(const ControllerLibrary& lib, int entry_index, int steps) {
  AdaptiveController c(lib, EstimatorParams{}, SwitchParams{}, default_robot(), kDt, entry_index);
  Level s;
  JointAngles prev{}, t{};
  double m = 0.0;
  for (int k = 0; k < steps; ++k) {
    c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
    if (k > 0) m = std::max(m, max_abs_diff(t, prev));
    prev = t;
  }
  return m;
}

// Run entry 0 for `before` steps, switch to entry 1, run `after` more; the
// largest per-step change from the switch on, and the jump at the switch step.
struct SwitchRun {
  double max_step = 0.0;
  double first_step = 0.0;
};
SwitchRun run_switch(const ControllerLibrary& lib, const SwitchParams& sp, int before, int after) {
  AdaptiveController c(lib, EstimatorParams{}, sp, default_robot(), kDt);
  Level s;
  JointAngles prev{}, t{};
  SwitchRun r;
  for (int k = 0; k < before + after; ++k) {
    if (k == before) c.begin_switch(1);
    c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
    if (k >= before) {
      const double d = max_abs_diff(t, prev);
      r.max_step = std::max(r.max_step, d);
      if (k == before) r.first_step = d;
    }
    prev = t;
  }
  EXPECT_EQ(c.active(), 1);
  return r;
}

}  // namespace

TEST(Controller, SharedNeuronsAreSameLegJointAndIndex) {
  const ControllerLibrary lib = two_structures();
  AdaptiveController c(lib, EstimatorParams{}, SwitchParams{}, default_robot(), kDt);
  const Network& a = c.network(0);
  const Network& b = c.network(1);
  ASSERT_EQ(a.neuron_count(), 12);
  ASSERT_EQ(b.neuron_count(), 20);
  const auto& shared = c.shared_neurons(0, 1);
  // Per leg: joint 0 shares min(2, 1) = 1 neuron, joint 1 min(1, 2) = 1; joint 2 is only in b.
  ASSERT_EQ(shared.size(), 8u);
  for (const auto& [i, k] : shared) {
    EXPECT_EQ(a.leg[static_cast<std::size_t>(i)], b.leg[static_cast<std::size_t>(k)]);
    EXPECT_EQ(a.joint[static_cast<std::size_t>(i)], b.joint[static_cast<std::size_t>(k)]);
    EXPECT_EQ(a.neuron_name(i), b.neuron_name(k));
  }
  EXPECT_EQ(c.shared_neurons(1, 0).size(), 8u);
  EXPECT_EQ(c.shared_neurons(0, 0).size(), 12u);
}

TEST(Controller, SwitchCarriesTheSharedOscillatorState) {
  const ControllerLibrary lib = two_structures();
  AdaptiveController c(lib, EstimatorParams{}, SwitchParams{}, default_robot(), kDt);
  Level s;
  JointAngles t{};
  for (int k = 0; k < 123; ++k) c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
  const OscillatorState before = c.state(0);
  c.begin_switch(1);
  EXPECT_EQ(c.active(), 1);
  EXPECT_EQ(c.previous(), 0);
  const OscillatorState& now = c.state(1);
  for (const auto& [i, k] : c.shared_neurons(0, 1)) {
    EXPECT_EQ(now.u[static_cast<std::size_t>(k)], before.u[static_cast<std::size_t>(i)]);
    EXPECT_EQ(now.v[static_cast<std::size_t>(k)], before.v[static_cast<std::size_t>(i)]);
  }
  // Neurons only the new structure has start from the documented initial state.
  std::vector<bool> carried(static_cast<std::size_t>(c.network(1).neuron_count()), false);
  for (const auto& [i, k] : c.shared_neurons(0, 1)) carried[static_cast<std::size_t>(k)] = true;
  for (int k = 0; k < c.network(1).neuron_count(); ++k) {
    if (carried[static_cast<std::size_t>(k)]) continue;
    EXPECT_EQ(now.u[static_cast<std::size_t>(k)], initial_inner_state(k, lib.entries[1].cpg));
    EXPECT_EQ(now.v[static_cast<std::size_t>(k)], 0.0);
  }
  // Both networks run during the blend, then only the new one.
  c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
  EXPECT_EQ(c.active_neurons(), 32);
  for (int k = 0; k < 60; ++k) c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
  EXPECT_FALSE(c.blending());
  EXPECT_EQ(c.active_neurons(), 20);
}

TEST(Controller, FreshHandoverStartsTheIncomingEntryFromItsInitialState) {
  const ControllerLibrary lib = two_structures();
  SwitchParams sp;
  sp.handover = Handover::kFresh;
  AdaptiveController c(lib, EstimatorParams{}, sp, default_robot(), kDt);
  Level s;
  JointAngles t{};
  for (int k = 0; k < 123; ++k) c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
  const OscillatorState before = c.state(0);
  c.begin_switch(1);
  const OscillatorState& now = c.state(1);
  for (int k = 0; k < c.network(1).neuron_count(); ++k) {
    EXPECT_EQ(now.u[static_cast<std::size_t>(k)], initial_inner_state(k, lib.entries[1].cpg));
    EXPECT_EQ(now.v[static_cast<std::size_t>(k)], 0.0);
  }
  // The shared neurons were away from their initial state: a carry would show.
  int differs = 0;
  for (const auto& [i, k] : c.shared_neurons(0, 1))
    differs += before.u[static_cast<std::size_t>(i)] != initial_inner_state(k, lib.entries[1].cpg);
  EXPECT_GT(differs, 0);
  EXPECT_EQ(now.time, before.time);
  // Only the two blended networks run, as under the shared handover.
  c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
  EXPECT_EQ(c.active_neurons(), 32);
}

TEST(Controller, RunningHandoverRunsEveryEntryOnTheSameSensorsAndKeepsItsState) {
  const ControllerLibrary lib = two_structures();
  SwitchParams sp;
  sp.handover = Handover::kRunning;
  AdaptiveController c(lib, EstimatorParams{}, sp, default_robot(), kDt);
  // The reference: entry 1's oscillator on its own, fed the same inputs.
  const Network alone = expand(lib.entries[1].genome);
  OscillatorState reference;
  reference.reset(alone, lib.entries[1].cpg);
  Level s;
  JointAngles t{};
  for (int k = 0; k < 123; ++k) {
    s.inputs[kPitch] = 0.02 * std::sin(0.1 * k);  // sensors that change, as a walking body's do
    c.step(s.inputs, s.inputs[kPitch], 0.0, s.contact, s.angles, t);
    oscillator_step(alone, lib.entries[1].cpg, s.inputs, kDt, reference);
    EXPECT_EQ(c.active_neurons(), 32);  // both entries, though only entry 0 drives
  }
  ASSERT_EQ(c.active(), 0);
  c.begin_switch(1);
  const OscillatorState& now = c.state(1);
  for (int k = 0; k < alone.neuron_count(); ++k) {
    EXPECT_EQ(now.u[static_cast<std::size_t>(k)], reference.u[static_cast<std::size_t>(k)]);
    EXPECT_EQ(now.v[static_cast<std::size_t>(k)], reference.v[static_cast<std::size_t>(k)]);
  }
  // The targets after the blend are entry 1's own, from its own running state.
  for (int k = 0; k < 60; ++k) {
    c.step(s.inputs, s.inputs[kPitch], 0.0, s.contact, s.angles, t);
    oscillator_step(alone, lib.entries[1].cpg, s.inputs, kDt, reference);
  }
  EXPECT_FALSE(c.blending());
  for (int k = 0; k < alone.neuron_count(); ++k)
    EXPECT_EQ(c.state(1).u[static_cast<std::size_t>(k)], reference.u[static_cast<std::size_t>(k)]);
  // A pinned entry runs alone.
  AdaptiveController pinned(lib, EstimatorParams{}, sp, default_robot(), kDt, 1);
  pinned.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
  EXPECT_EQ(pinned.active_neurons(), 20);
}

TEST(Controller, RunningHandoverIsTheSharedOneBetweenEntriesOfOneGenome) {
  // Two labels, one genome: its two running copies have one state, all of
  // which the shared handover carries, so the targets agree bit for bit.
  ControllerLibrary lib = two_structures();
  lib.entries[1] = entry("rough", lib.entries[0].genome);
  lib.entries[1].cpg = lib.entries[0].cpg;
  SwitchParams running;
  running.handover = Handover::kRunning;
  AdaptiveController shared_c(lib, EstimatorParams{}, SwitchParams{}, default_robot(), kDt);
  AdaptiveController running_c(lib, EstimatorParams{}, running, default_robot(), kDt);
  Level s;
  JointAngles a{}, b{};
  for (int k = 0; k < 900; ++k) {
    if (k % 200 == 50) {
      shared_c.begin_switch(1 - shared_c.active());
      running_c.begin_switch(1 - running_c.active());
    }
    s.inputs[kPitch] = 0.02 * std::sin(0.1 * k);
    shared_c.step(s.inputs, s.inputs[kPitch], 0.0, s.contact, s.angles, a);
    running_c.step(s.inputs, s.inputs[kPitch], 0.0, s.contact, s.angles, b);
    ASSERT_EQ(max_abs_diff(a, b), 0.0) << "step " << k;
  }
  EXPECT_GE(shared_c.switch_count(), 5);  // ours, and the estimator's own
  EXPECT_EQ(shared_c.switch_count(), running_c.switch_count());
  // And between two different structures they differ: the test can tell.
  const ControllerLibrary two = two_structures();
  const SwitchRun shared_run = run_switch(two, SwitchParams{}, 123, 100);
  const SwitchRun running_run = run_switch(two, running, 123, 100);
  EXPECT_NE(shared_run.max_step, running_run.max_step);
}

TEST(Controller, SwitchKeepsJointTargetsContinuous) {
  const ControllerLibrary lib = two_structures();
  // The bound: what either structure moves in one step on its own, plus the
  // blend's share of the gap between them (blend 0.5 s: at most 1.5 * 0.01 / 0.5
  // = 3 % of it per step; the gap is below 2 rad).
  const double own = std::max(own_max_step(lib, 0, 400), own_max_step(lib, 1, 400));
  const double bound = own + 0.03 * 2.0;
  for (int before : {77, 150, 233}) {  // different oscillator phases
    const SwitchRun blended = run_switch(lib, SwitchParams{}, before, 100);
    EXPECT_LE(blended.max_step, bound) << "switch at step " << before;
    // Without the blend the same switch jumps: the test can tell them apart.
    SwitchParams instant;
    instant.blend_seconds = 0.0;
    const SwitchRun raw = run_switch(lib, instant, before, 100);
    EXPECT_GT(raw.first_step, bound) << "switch at step " << before;
    EXPECT_GT(raw.first_step, 4.0 * blended.first_step);
    std::printf("switch at step %d: bound %.4f rad/step, blended max %.4f (first %.4f), instant first %.4f\n", before,
                bound, blended.max_step, blended.first_step, raw.first_step);
  }
}

TEST(Controller, HoldPreventsChatteringWhenTheEstimateFlips) {
  ControllerLibrary lib = two_structures();
  lib.entries[1] = entry("slope:14", lib.entries[1].genome);
  EstimatorParams ep;
  ep.dwell_seconds = 0.0;  // let the estimate itself flip
  ep.incline_window_seconds = 0.05;
  ep.slope_exit_deg = ep.slope_enter_deg;  // and no Schmitt trigger either
  ep.rough_enter_factor = 100.0;           // the flips themselves must not read as rough ground
  ep.rough_exit_factor = 100.0;
  SwitchParams sp;  // min_hold_seconds = 1
  AdaptiveController c(lib, ep, sp, default_robot(), kDt);
  Level s;
  JointAngles t{};
  int flips = 0;
  GroundClass last = GroundClass::kFlat;
  for (int k = 0; k < 1000; ++k) {  // 10 s; the body pitch flips 0 <-> 14 deg every 0.2 s
    const double pitch = ((k / 20) % 2) ? 14.0 * M_PI / 180.0 : 0.0;
    c.step(s.inputs, pitch, 0.0, s.contact, s.angles, t);
    flips += c.estimator().estimate().cls != last;
    last = c.estimator().estimate().cls;
  }
  EXPECT_GE(flips, 40);               // the estimate chatters ...
  EXPECT_LE(c.switch_count(), 10);    // ... the structure changes at most once a second
}

TEST(Controller, StepsAllocateNothingAcrossSwitches) {
  const ControllerLibrary lib = level_and_steep();
  for (const double stand : {0.0, 0.3}) {
    for (Handover handover : {Handover::kShared, Handover::kFresh, Handover::kRunning}) {
      SwitchParams sp;
      sp.handover = handover;
      sp.stand_before_steeper_seconds = stand;
      sp.stand_on_pitch_deg = stand > 0.0 ? 10.0 : 0.0;  // and the pitch reflex, on every 7th sample's pitch
      AdaptiveController c(lib, EstimatorParams{}, sp, default_robot(), kDt);
      Level s;
      JointAngles t{};
      c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
      const long before = test::heap_allocations();
      for (int k = 0; k < 2000; ++k) {
        if (k % 300 == 100) c.begin_switch(1 - c.active());
        c.step(s.inputs, k % 7 == 0 ? 0.3 : 0.0, 0.0, s.contact, s.angles, t);
      }
      EXPECT_EQ(test::heap_allocations() - before, 0) << to_string(handover) << ", stance " << stand << " s";
      EXPECT_GE(c.switch_count(), 6);
    }
  }
}

TEST(Controller, SelectsTheEntryForTheCondition) {
  ControllerLibrary lib;
  lib.entries.push_back(entry("rough", shaped_genome({1})));
  lib.entries.push_back(entry("flat", shaped_genome({1})));
  lib.entries.push_back(entry("slope:14", shaped_genome({1})));
  lib.entries.push_back(entry("slope:5", shaped_genome({1})));
  const SwitchParams sp;
  auto sel = [&](GroundClass cls, double deg, int current) { return select_entry(lib, Condition{cls, deg}, current, sp); };
  EXPECT_EQ(sel(GroundClass::kFlat, 0.0, -1), 1);
  EXPECT_EQ(sel(GroundClass::kRough, 0.0, -1), 0);
  EXPECT_EQ(sel(GroundClass::kSlope, 12.0, -1), 2);
  EXPECT_EQ(sel(GroundClass::kSlope, 7.0, -1), 3);
  EXPECT_EQ(sel(GroundClass::kSlope, 10.0, 3), 3);   // within the margin: keep the active slope entry
  EXPECT_EQ(sel(GroundClass::kSlope, 11.0, 3), 2);
  EXPECT_EQ(sel(GroundClass::kSlope, -14.0, -1), 0);  // no downhill entry within tolerance: the generalist, rough
  lib.entries.erase(lib.entries.begin() + 1);         // no flat entry
  EXPECT_EQ(sel(GroundClass::kFlat, 0.0, -1), 0);     // rough stands in
  lib.entries.erase(lib.entries.begin());             // no rough entry either
  EXPECT_EQ(sel(GroundClass::kRough, 0.0, -1), 1);    // the slope entry nearest to level: slope:5
}


// Over a crest the estimate falls from the slope's angle through every gentler
// one: with hold_steeper_slope the active slope entry stays until the
// estimate leaves the slope class or asks for a steeper entry.
TEST(Controller, HoldsTheSteeperSlopeEntryOverACrest) {
  ControllerLibrary lib;
  lib.entries.push_back(entry("rough", shaped_genome({1})));
  lib.entries.push_back(entry("slope:5", shaped_genome({1})));
  lib.entries.push_back(entry("slope:14", shaped_genome({1})));
  lib.entries.push_back(entry("slope:20", shaped_genome({1})));
  SwitchParams sp;
  auto sel = [&](GroundClass cls, double deg, int current) { return select_entry(lib, Condition{cls, deg}, current, sp); };
  // Without the hold, an incline of 6 deg on the way down leaves slope:14
  // for slope:5.
  EXPECT_EQ(sel(GroundClass::kSlope, 6.0, 2), 1);
  EXPECT_EQ(sel(GroundClass::kSlope, 40.0, 2), 0);  // steeper than every entry: the generalist
  sp.hold_steeper_slope = true;
  EXPECT_EQ(sel(GroundClass::kSlope, 6.0, 2), 2);
  EXPECT_EQ(sel(GroundClass::kSlope, 3.6, 2), 2);
  EXPECT_EQ(sel(GroundClass::kFlat, 0.0, 2), 0);       // off the slope: the ground's own entry (rough stands in)
  EXPECT_EQ(sel(GroundClass::kSlope, 19.0, 2), 3);     // a steeper slope: the steeper entry
  EXPECT_EQ(sel(GroundClass::kSlope, 40.0, 2), 3);     // steeper than every entry: the steepest, not rough
  EXPECT_EQ(sel(GroundClass::kSlope, -8.0, 2), 0);     // a slope the other way is not held
  EXPECT_EQ(sel(GroundClass::kSlope, 13.0, 1), 2);     // from a gentler entry the rule is unchanged
  // Without a gentler slope entry, 8.8 deg is within 5 deg of none: the
  // generalist without the hold, the climbing gait with it.
  lib.entries.erase(lib.entries.begin() + 1);
  EXPECT_EQ(sel(GroundClass::kSlope, 8.8, 1), 1);
  sp.hold_steeper_slope = false;
  EXPECT_EQ(sel(GroundClass::kSlope, 8.8, 1), 0);
}

TEST(Controller, CrestToGentlerSlopeStepsDownOneEntryAtATime) {
  ControllerLibrary lib;
  lib.entries.push_back(entry("rough", shaped_genome({1})));
  lib.entries.push_back(entry("slope:5", shaped_genome({1})));
  lib.entries.push_back(entry("slope:14", shaped_genome({1})));
  lib.entries.push_back(entry("slope:20", shaped_genome({1})));
  lib.entries.push_back(entry("slope:-14", shaped_genome({1})));
  SwitchParams sp;
  sp.hold_steeper_slope = true;
  auto sel = [&](GroundClass cls, double deg, int current) { return select_entry(lib, Condition{cls, deg}, current, sp); };
  EXPECT_EQ(sel(GroundClass::kFlat, 0.0, 3), 0);  // off: the ground's own entry
  sp.crest_to_gentler_slope = true;
  EXPECT_EQ(sel(GroundClass::kFlat, 0.0, 3), 2);   // 20 -> 14, not 20 -> -14 or rough
  EXPECT_EQ(sel(GroundClass::kRough, 0.0, 2), 1);  // 14 -> 5
  EXPECT_EQ(sel(GroundClass::kFlat, 0.0, 1), 0);   // 5 -> the ground's own entry
  EXPECT_EQ(sel(GroundClass::kFlat, 0.0, 4), 0);   // no gentler downhill entry
  EXPECT_EQ(sel(GroundClass::kFlat, 0.0, 0), 0);   // not on a slope entry: unchanged
  EXPECT_EQ(sel(GroundClass::kSlope, 6.0, 3), 3);  // on the slope the hold rules
  sp.hold_steeper_slope = false;                   // it is a refinement of the hold
  EXPECT_EQ(sel(GroundClass::kFlat, 0.0, 3), 0);
}

// With crest_hold_seconds the hold gives way after keeping the active slope
// entry that long against an estimate that asks for a gentler one: a climbing
// gait that stalls on a crest (its hind feet on the slope, the estimate a
// gentle slope) otherwise stands there for good. The estimate here comes from
// the body pitch over a stance on level legs.
TEST(Controller, CrestHoldGivesWayAfterItsTimeout) {
  ControllerLibrary lib;
  lib.entries.push_back(entry("rough", shaped_genome({1})));
  lib.entries.push_back(entry("slope:14", shaped_genome({1})));
  lib.entries.push_back(entry("slope:20", shaped_genome({1})));
  EstimatorParams ep;  // short windows: the estimate follows within a few samples
  ep.dwell_seconds = 0.05;
  ep.incline_window_seconds = 0.05;
  ep.rough_window_seconds = 0.05;
  const double deg = M_PI / 180.0;
  // Run `seconds` at `pitch_deg`; the sample of the first switch, or -1.
  struct Run {
    int gentler_from = -1;  // first sample the estimate is a gentler slope
    int switched_at = -1;
  };
  auto walk = [&](AdaptiveController& c, double pitch_deg, int samples) {
    Level s;
    JointAngles t{};
    Run r;
    const int before = c.switch_count();
    for (int k = 0; k < samples; ++k) {
      c.step(s.inputs, pitch_deg * deg, 0.0, s.contact, s.angles, t);
      const Condition& e = c.estimator().estimate();
      if (r.gentler_from < 0 && e.cls == GroundClass::kSlope && e.slope_deg < 19.0) r.gentler_from = k;
      if (r.switched_at < 0 && c.switch_count() > before) r.switched_at = k;
    }
    return r;
  };
  SwitchParams sp;
  sp.hold_steeper_slope = true;
  sp.crest_to_gentler_slope = true;
  sp.crest_hold_seconds = 0.5;
  {
    AdaptiveController c(lib, ep, sp, default_robot(), kDt);
    c.reset(2);
    EXPECT_EQ(walk(c, 20.0, 200).switched_at, -1) << "on the slope the estimate asks for the active entry";
    EXPECT_EQ(walk(c, 40.0, 200).switched_at, -1) << "steeper than every entry: the hold answers, no timeout runs";
    // On the crest at 6 deg (no entry within 5 deg: the estimate asks for the
    // generalist) the hold keeps slope:20 for 0.5 s, then hands over one step down.
    const Run r = walk(c, 6.0, 120);
    ASSERT_GE(r.gentler_from, 0);
    ASSERT_GE(r.switched_at, 0) << "the hold gave way";
    EXPECT_EQ(r.switched_at - r.gentler_from, 49) << "on the 50th sample held, after crest_hold_seconds";
    EXPECT_EQ(c.active(), 1) << "crest_to_gentler_slope: the next gentler slope entry, not rough";
    EXPECT_EQ(c.crest_timeout_count(), 1);
    // Then slope:14 is held against the 6 deg estimate too, and gives way to
    // rough (after min_hold_seconds from the last switch).
    walk(c, 6.0, 200);
    EXPECT_EQ(c.active(), 0);
    EXPECT_EQ(c.crest_timeout_count(), 2);
  }
  {
    // An estimate that returns to the slope's angle before the timeout starts it again.
    AdaptiveController c(lib, ep, sp, default_robot(), kDt);
    c.reset(2);
    walk(c, 20.0, 100);
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(walk(c, 6.0, 35).switched_at, -1) << i;
      walk(c, 20.0, 20);
    }
    EXPECT_EQ(c.active(), 2);
    EXPECT_EQ(c.crest_timeout_count(), 0);
  }
  {
    // Without crest_to_gentler_slope the timeout hands over to what the estimate asks for.
    SwitchParams plain = sp;
    plain.crest_to_gentler_slope = false;
    AdaptiveController c(lib, ep, plain, default_robot(), kDt);
    c.reset(2);
    walk(c, 20.0, 100);
    walk(c, 6.0, 200);
    EXPECT_EQ(c.active(), 0);
    EXPECT_EQ(c.crest_timeout_count(), 1);
  }
  {
    // Off (0, the default): the hold keeps the climbing gait on the crest for good.
    SwitchParams off = sp;
    off.crest_hold_seconds = 0.0;
    AdaptiveController c(lib, ep, off, default_robot(), kDt);
    c.reset(2);
    walk(c, 20.0, 100);
    EXPECT_EQ(walk(c, 6.0, 3000).switched_at, -1);
    EXPECT_EQ(c.active(), 2);
    EXPECT_EQ(c.crest_timeout_count(), 0);
  }
}

// A switch to a steeper slope entry holds the stance for
// stand_before_steeper_seconds, with the incoming oscillator waiting, then
// fades in from the stance; a switch to a gentler entry does not stand (and
// StepsAllocateNothingAcrossSwitches covers stances too).
TEST(Controller, StandsBeforeASteeperSlopeEntryThenFadesInFromTheStance) {
  const ControllerLibrary lib = level_and_steep();
  const JointAngles stance = stance_angles(default_robot());
  for (Handover handover : {Handover::kShared, Handover::kFresh, Handover::kRunning}) {
    SwitchParams sp;
    sp.handover = handover;
    sp.stand_before_steeper_seconds = 0.3;
    AdaptiveController c(lib, EstimatorParams{}, sp, default_robot(), kDt);
    Level s;
    JointAngles t{};
    for (int k = 0; k < 123; ++k) c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
    ASSERT_GT(max_abs_diff(t, stance), 0.05) << "the gait moves away from the stance";
    c.begin_switch(1);
    const OscillatorState waiting = c.state(1);
    for (int k = 0; k < 30; ++k) {
      EXPECT_TRUE(c.standing()) << k;
      EXPECT_TRUE(c.blending());
      c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
      ASSERT_EQ(max_abs_diff(t, stance), 0.0) << "sample " << k << " of the stance, " << to_string(handover);
      EXPECT_EQ(c.switch_count(), 1) << "no switch during the stance";
    }
    EXPECT_FALSE(c.standing());
    if (handover == Handover::kRunning) {
      EXPECT_NE(c.state(1).u, waiting.u) << "a running oscillator runs on";
    } else {
      EXPECT_EQ(c.state(1).u, waiting.u) << "the incoming oscillator waits for the stance";
      EXPECT_EQ(c.state(1).v, waiting.v);
    }
    // Then the blend from the stance: the first target is next to it, and
    // after blend_seconds only the entry drives.
    c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
    EXPECT_GT(max_abs_diff(t, stance), 0.0);
    EXPECT_LT(max_abs_diff(t, stance), 0.01);
    for (int k = 0; k < 60; ++k) c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
    EXPECT_FALSE(c.blending());
    EXPECT_EQ(c.blend_weight(), 1.0);
    // Back to the level entry: no stance, the usual blend from entry 1.
    c.begin_switch(0);
    EXPECT_FALSE(c.standing());
    EXPECT_EQ(c.previous(), 1);
  }
}

// The crouched stance (stand_crouch_rad): hip_x and ankle + c, knee + 2c on
// every leg, within the joint limits.
TEST(Controller, CrouchedStanceFlexesHipAnkleAndTwiceTheKneeWithinLimits) {
  const ControllerLibrary lib = level_and_steep();
  const Robot robot = default_robot();
  SwitchParams sp;
  EXPECT_EQ(max_abs_diff(AdaptiveController(lib, EstimatorParams{}, sp, robot, kDt).stand_pose(), stance_angles(robot)), 0.0)
      << "the default: the robot's stance";
  sp.stand_crouch_rad = 0.2;
  JointAngles want = stance_angles(robot);
  for (auto& leg : want) {
    leg[kHipX] += 0.2;
    leg[kKnee] += 2.0 * 0.2;
    leg[kAnkle] += 0.2;
  }
  EXPECT_EQ(max_abs_diff(AdaptiveController(lib, EstimatorParams{}, sp, robot, kDt).stand_pose(), want), 0.0);
  sp.stand_crouch_rad = 1.0;  // the knee would pass its limit
  const JointAngles deep = AdaptiveController(lib, EstimatorParams{}, sp, robot, kDt).stand_pose();
  const JointAngles stance = stance_angles(robot);
  for (int leg = 0; leg < kLegs; ++leg) {
    const auto& want_leg = stance[static_cast<std::size_t>(leg)];
    const auto& got = deep[static_cast<std::size_t>(leg)];
    EXPECT_EQ(got[kHipY], want_leg[kHipY]);
    EXPECT_EQ(got[kHipX], std::min(want_leg[kHipX] + 1.0, robot.limits[kHipX].hi));
    EXPECT_EQ(got[kKnee], std::min(want_leg[kKnee] + 2.0, robot.limits[kKnee].hi));
    EXPECT_EQ(got[kAnkle], std::min(want_leg[kAnkle] + 1.0, robot.limits[kAnkle].hi));
    EXPECT_EQ(got[kKnee], robot.limits[kKnee].hi) << "clamped";
  }
}

// The pitch reflex (stand_on_pitch_deg): on a level entry a pitch beyond the
// threshold starts the (crouched) stance at once, without a switch, and the
// entry then fades in again from it; not below the threshold, not on a slope
// entry, not with the option off.
TEST(Controller, PitchBeyondTheThresholdOnALevelEntryStartsTheStance) {
  const ControllerLibrary lib = level_and_steep();
  SwitchParams sp;
  sp.handover = Handover::kFresh;
  sp.stand_before_steeper_seconds = 0.3;
  sp.stand_on_pitch_deg = 10.0;
  sp.stand_crouch_rad = 0.2;
  const double below = 9.9 * M_PI / 180.0, beyond = 10.1 * M_PI / 180.0;
  AdaptiveController c(lib, EstimatorParams{}, sp, default_robot(), kDt);
  const JointAngles pose = c.stand_pose();
  Level s;
  JointAngles t{};
  for (int k = 0; k < 20; ++k) c.step(s.inputs, below, 0.0, s.contact, s.angles, t);
  EXPECT_FALSE(c.standing());
  EXPECT_EQ(c.reflex_count(), 0) << "not below the threshold";
  ASSERT_GT(max_abs_diff(t, pose), 0.05) << "the gait drives";
  c.step(s.inputs, -beyond, 0.0, s.contact, s.angles, t);  // nose down counts too
  EXPECT_TRUE(c.standing());
  EXPECT_TRUE(c.reflex());
  EXPECT_EQ(c.reflex_count(), 1);
  EXPECT_EQ(c.active(), 0) << "a reflex is no switch";
  EXPECT_EQ(c.switch_count(), 0);
  EXPECT_EQ(max_abs_diff(t, pose), 0.0);
  const OscillatorState waiting = c.state(0);
  for (int k = 1; k < 30; ++k) {
    c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
    ASSERT_EQ(max_abs_diff(t, pose), 0.0) << "sample " << k << " of the stance";
  }
  EXPECT_FALSE(c.standing());
  EXPECT_FALSE(c.reflex());
  EXPECT_EQ(c.state(0).u, waiting.u) << "the entry's oscillator waits for the stance";
  c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
  EXPECT_GT(max_abs_diff(t, pose), 0.0) << "then it fades in from the stance";
  EXPECT_LT(max_abs_diff(t, pose), 0.01);
  for (int k = 0; k < 60; ++k) c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
  EXPECT_FALSE(c.blending());

  // A switch to a steeper entry during the reflex starts the stance again.
  c.step(s.inputs, beyond, 0.0, s.contact, s.angles, t);
  ASSERT_TRUE(c.reflex());
  for (int k = 0; k < 10; ++k) c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
  c.begin_switch(1);
  EXPECT_FALSE(c.reflex());
  for (int k = 0; k < 30; ++k) {
    EXPECT_TRUE(c.standing()) << k;
    c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
    ASSERT_EQ(max_abs_diff(t, pose), 0.0) << "sample " << k << " of the switch's stance";
  }
  for (int k = 0; k < 60; ++k) c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
  ASSERT_FALSE(c.blending());
  c.step(s.inputs, 3.0 * beyond, 0.0, s.contact, s.angles, t);
  EXPECT_FALSE(c.standing()) << "no reflex on a slope entry";
  EXPECT_EQ(c.reflex_count(), 2);

  sp.stand_on_pitch_deg = 0.0;
  AdaptiveController off(lib, EstimatorParams{}, sp, default_robot(), kDt);
  for (int k = 0; k < 20; ++k) off.step(s.inputs, 1.0, 0.0, s.contact, s.angles, t);
  EXPECT_EQ(off.reflex_count(), 0) << "off: no reflex at any pitch";
}

// A switch during the reflex's stance to an entry that is not steeper (here
// flat to rough) ends the stance, and the new entry fades in from it.
TEST(Controller, ASwitchToALevelEntryDuringThePitchReflexFadesInFromTheStance) {
  const ControllerLibrary lib = two_structures();
  SwitchParams sp;
  sp.stand_before_steeper_seconds = 0.3;
  sp.stand_on_pitch_deg = 10.0;
  sp.stand_crouch_rad = 0.2;
  AdaptiveController c(lib, EstimatorParams{}, sp, default_robot(), kDt);
  const JointAngles pose = c.stand_pose();
  Level s;
  JointAngles t{};
  for (int k = 0; k < 20; ++k) c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
  c.step(s.inputs, 0.2, 0.0, s.contact, s.angles, t);
  ASSERT_TRUE(c.reflex());
  c.begin_switch(1);
  EXPECT_FALSE(c.standing()) << "not steeper: the stance ends";
  EXPECT_TRUE(c.blending());
  EXPECT_EQ(c.previous(), -1) << "the fade starts from the stance, not from the flat entry";
  c.step(s.inputs, 0.0, 0.0, s.contact, s.angles, t);
  EXPECT_GT(max_abs_diff(t, pose), 0.0);
  EXPECT_LT(max_abs_diff(t, pose), 0.01);
}

// During the reflex's stance the estimate may switch: a steep pitch read as
// a slope calls the slope entry before the reflex's stance has ended.
TEST(Controller, TheEstimateMaySwitchDuringThePitchReflex) {
  const ControllerLibrary lib = level_and_steep();
  SwitchParams sp;
  sp.stand_before_steeper_seconds = 1.0;
  sp.stand_on_pitch_deg = 10.0;
  EstimatorParams ep;  // short windows: the estimate follows within a few samples
  ep.dwell_seconds = 0.05;
  ep.incline_window_seconds = 0.05;
  ep.rough_window_seconds = 0.05;
  AdaptiveController c(lib, ep, sp, default_robot(), kDt);
  Level s;
  JointAngles t{};
  const double pitch = 20.0 * M_PI / 180.0;
  int switched_at = -1;
  for (int k = 0; k < 100 && switched_at < 0; ++k) {
    c.step(s.inputs, pitch, 0.0, s.contact, s.angles, t);
    if (c.switch_count() > 0) switched_at = k;
  }
  EXPECT_EQ(c.reflex_count(), 1);
  ASSERT_GE(switched_at, 1) << "the reflex first, then the switch";
  EXPECT_LT(switched_at, 100) << "before the reflex's 1 s stance ended";
  EXPECT_EQ(c.active(), 1);
  EXPECT_TRUE(c.standing()) << "the switch's own stance";
}

// The adaptive controller in the one control loop (AdaptRunner on
// EpisodeRunner, its estimator scored by an observer, the reality gap on)
// allocates nothing per sample: a 4 s episode allocates exactly what a 1 s one
// does. On a plane: ODE's heightfield collider (courses, rough ground) itself
// allocates with operator new, which is ODE's, not the loop's.
TEST(AdaptRunner, TheLoopAllocatesNothingPerSample) {
  const ControllerLibrary lib = load_library_file(QUADEVO_SOURCE_DIR "/tests/data/library/library.json");
  AdaptOptions o;
  o.rough_baselines.assign(lib.entries.size(), 0.7);  // no calibration walk
  auto allocations = [&](double seconds) {
    World w = default_world(parse_terrain("slope:5", "test"));
    w.episode.seconds = seconds;
    w.episode.sensor_noise_deg = 1.0;
    w.episode.contact_error = 0.02;
    w.episode.control_delay_samples = 2;
    AdaptRunner runner(w, lib, o);
    runner.run();  // the first episode sizes everything
    const test::AllocationCounter counter;
    const AdaptResult r = runner.run();
    EXPECT_EQ(r.episode.samples, static_cast<int>(std::lround(seconds / w.episode.control_dt))) << "it must not fall";
    return counter.count();
  };
  EXPECT_EQ(allocations(1.0), allocations(4.0));
}
