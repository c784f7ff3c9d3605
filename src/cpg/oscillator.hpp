#pragma once
// Integration of the Matsuoka oscillator, paper eqs. (1)-(3):
//   tau  du_i/dt = (u0 - u_i - sum_j w_ij y_j J_j + sum_l m_il s_l - b v_i) tau_f
//   tau' dv_i/dt = (y_i - v_i) tau_f
//   y_i = max(u_i, 0)
// Classic RK4 with `substeps` equal sub-steps per control sample; the sensors
// are held constant over the sample (zero-order hold). docs/model.md.
#include <array>
#include <functional>
#include <vector>

#include "cpg/network.hpp"
#include "cpg/params.hpp"

namespace quadevo {

using SensorInputs = std::array<double, kSensors>;

// Mutable state of one network: per worker, allocated once by reset().
struct OscillatorState {
  std::vector<double> u, v;      // inner state, self-inhibition (size n)
  std::vector<double> y;         // outputs max(u,0) at the current time (size n)
  std::vector<double> scratch;   // RK4 stages: 8 blocks of n
  double time = 0.0;             // s since reset
  // False once any inner state left [-kBoundedState, kBoundedState] (or became
  // NaN) at the end of a control sample. While it holds, no product in eq. 1
  // can overflow, so a synapse of gain 0 adds an exact 0 (genome/phenotype.hpp).
  bool bounded = true;

  // Size the buffers for `net` and set the documented initial state.
  void reset(const Network& net, const CpgParams& params);
};

// |u| beyond this counts as unbounded (see OscillatorState::bounded).
constexpr double kBoundedState = 1e100;

// Initial inner state of neuron i: a small, deterministic, distinct value that
// breaks the symmetry between mutually inhibiting neurons and mirrored legs.
double initial_inner_state(int neuron, const CpgParams& params);

// Advance the state by dt seconds. Allocates nothing.
void oscillator_step(const Network& net, const CpgParams& params, const SensorInputs& s,
                     double dt, OscillatorState& state);

// Eq. (4): Theta of every (leg, evolved joint), Theta = sum_j J_j y_j.
using JointSignals = std::array<std::array<double, kMaxEvolvedJoints>, kLegs>;
void joint_signals(const Network& net, const OscillatorState& state, JointSignals& theta);

// The network open loop (all sensors 0), as `quadevo cpg` and the Python
// package's open_loop integrate it: row(k, state, theta) sees the state at
// k * dt (s) for k = 0 (after the reset) .. samples.
void run_open_loop(const Network& net, const CpgParams& params, long samples, double dt,
                   const std::function<void(long k, const OscillatorState& state, const JointSignals& theta)>& row);

}  // namespace quadevo
