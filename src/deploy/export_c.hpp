#pragma once
// Deployment: an evolved controller as one self-contained C99 header
// (docs/deploy.md). The expanded network, the oscillator (eqs. 1-3, RK4), the
// joint signals (eq. 4) and the joint mapping (eqs. 5-8) become constant
// arrays and two functions, with no allocation, no library and no
// floating-point operation that the simulator's controller does not do in the
// same order: compiled without FP contraction it gives the simulator's joint
// targets bit for bit for the same sensor readings.
#include <string>

#include "cpg/network.hpp"
#include "eval/world.hpp"

namespace quadevo {

struct ExportOptions {
  std::string name = "quadevo_gait";  // C identifier prefix of everything in the header
  std::string provenance;             // one line for the header's comment (genome file, run, ...)
};

// Throws InputError when options.name is no C identifier (field "--name").
// Uses world.cpg (constants, coupling), world.joint_map, world.episode.control_dt
// and world.robot (stance and joint limits).
std::string export_c_controller(const Network& net, const World& world, const ExportOptions& options);

}  // namespace quadevo
