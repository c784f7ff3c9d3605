#pragma once
// The quadruped's layout: its legs, the physical joints of a leg, one set of
// joint angles, and their names. Every layer that speaks of legs and joints
// (cpg, sim, eval, deploy, adapt, report) takes them from here; this module
// depends on nothing.
//
// Angles are leg-local (docs/model.md): hip_y positive = abduction (foot
// outward); hip_x, knee and ankle rotate in the sagittal plane with hip_x
// positive = leg swings forward, knee positive = flexion, and the sole's pitch
// is hip_x - knee + ankle.
#include <array>

namespace quadevo {

// Legs are indexed 2*hind + right, so mirrors are XORs of the index:
// lateral mirror = leg ^ 1, front-back mirror = leg ^ 2, diagonal = leg ^ 3.
constexpr int kLegs = 4;
enum Leg : int { kFrontLeft = 0, kFrontRight = 1, kHindLeft = 2, kHindRight = 3 };
inline constexpr bool is_right(int leg) { return (leg & 1) != 0; }
inline constexpr bool is_hind(int leg) { return (leg & 2) != 0; }

// The physical joints of a leg, in the order the simulator and traces use.
constexpr int kJointsPerLeg = 4;
enum PhysJoint : int { kHipY = 0, kHipX = 1, kKnee = 2, kAnkle = 3 };

const char* leg_name(int leg);          // "leg1".."leg4" (paper's P1..P4); "leg?" out of range
const char* phys_joint_name(int joint);  // "hip_y", "hip_x", "knee", "ankle"; "joint?" out of range

using JointAngles = std::array<std::array<double, kJointsPerLeg>, kLegs>;  // [leg][PhysJoint], rad

}  // namespace quadevo
