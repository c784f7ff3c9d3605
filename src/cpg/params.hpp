#pragma once
// Constants of the Matsuoka oscillator (paper eqs. 1-3) and of the mapping from
// neuron outputs to joint angles (eqs. 4-8). Defaults: docs/model.md.

#include <string>

namespace quadevo {

// How a motor synapse's source operator J enters eq. 1 (docs/model.md):
// kPaper: as written, -sum_j w_ij J_j y_j, so a source with J = -1 excites;
// kInhibitory: J only in eq. 4, -sum_j w_ij y_j, every synapse with w > 0
// inhibits (Matsuoka's form), so (+, -) pairs can be flexor/extensor oscillators.
enum class CouplingMode : int { kPaper = 0, kInhibitory = 1 };
const char* to_string(CouplingMode mode);  // "paper", "inhibitory"
// Throws InputError "<where>: expected \"paper\" or \"inhibitory\", got ...".
CouplingMode parse_coupling(const std::string& text, const std::string& where);

struct CpgParams {
  double tau = 0.05;        // time constant of the inner state u (s)       [Taga 1991]
  double tau_adapt = 0.6;   // time constant of the self-inhibition v (s), tau'
  double b = 2.5;           // adaptation rate (dimensionless)
  double u0 = 1.0;          // tonic external input (dimensionless)
  double tau_f = 1.0;       // frequency factor; multiplies both right-hand sides
  int substeps = 4;         // RK4 sub-steps per control sample (0.01 s -> 2.5 ms)
  CouplingMode coupling = CouplingMode::kPaper;
};

struct JointMapParams {
  double gain = 0.5;               // rad of joint angle per unit of Theta (eq. 4)
  double hip_y_fallback_gain = 0.5;  // scale of eq. 5's left-right difference (rad/rad)
};

}  // namespace quadevo
