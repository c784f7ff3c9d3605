#include "cpg/oscillator.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace quadevo {

const char* to_string(CouplingMode mode) { return mode == CouplingMode::kInhibitory ? "inhibitory" : "paper"; }

CouplingMode parse_coupling(const std::string& text, const std::string& where) {
  if (text == "paper") return CouplingMode::kPaper;
  if (text == "inhibitory") return CouplingMode::kInhibitory;
  throw_input_error(where, "", "\"paper\" or \"inhibitory\"", "'" + text + "'");
}

double initial_inner_state(int neuron, const CpgParams& params) {
  // Golden-ratio sequence in [0, 1): well spread, distinct for every index.
  const double frac = std::fmod(0.6180339887498949 * (neuron + 1), 1.0);
  return 0.1 * params.u0 * frac;
}

void OscillatorState::reset(const Network& net, const CpgParams& params) {
  const auto n = static_cast<std::size_t>(net.neuron_count());
  u.assign(n, 0.0);
  v.assign(n, 0.0);
  y.assign(n, 0.0);
  scratch.assign(8 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = initial_inner_state(static_cast<int>(i), params);
    y[i] = std::max(u[i], 0.0);
  }
  time = 0.0;
  bounded = true;
}

namespace {

// Derivatives of (u, v) at state (u, v); writes du, dv. y is computed on the fly.
inline void derivatives(const Network& net, const CpgParams& p, const SensorInputs& s,
                        const double* u, const double* v, double* du, double* dv) {
  const int n = net.neuron_count();
  const double ku = p.tau_f / p.tau;
  const double kv = p.tau_f / p.tau_adapt;
  const int* mb = net.motor_begin.data();
  const int* ms = net.motor_src.data();
  // kPaper: the folded gain w * J_src; kInhibitory: w alone.
  const double* mg = p.coupling == CouplingMode::kInhibitory ? net.motor_weight.data() : net.motor_gain.data();
  const int* sb = net.sensor_begin.data();
  const int* ss = net.sensor_src.data();
  const double* sw = net.sensor_weight.data();
  for (int i = 0; i < n; ++i) {
    double motor = 0.0;
    for (int k = mb[i]; k < mb[i + 1]; ++k) motor += mg[k] * std::max(u[ms[k]], 0.0);
    double sensory = 0.0;
    for (int k = sb[i]; k < sb[i + 1]; ++k) sensory += sw[k] * s[static_cast<std::size_t>(ss[k])];
    const double yi = std::max(u[i], 0.0);
    du[i] = ku * (p.u0 - u[i] - motor + sensory - p.b * v[i]);
    dv[i] = kv * (yi - v[i]);
  }
}

}  // namespace

void oscillator_step(const Network& net, const CpgParams& params, const SensorInputs& s,
                     double dt, OscillatorState& st) {
  const int n = net.neuron_count();
  if (n == 0) {
    st.time += dt;
    return;
  }
  const int m = std::max(params.substeps, 1);
  const double h = dt / m;
  double* ut = st.scratch.data();  // trial state
  double* vt = ut + n;
  double* ku = vt + n;             // stage derivative
  double* kv = ku + n;
  double* su = kv + n;             // weighted sum of stages
  double* sv = su + n;
  double* u = st.u.data();
  double* v = st.v.data();
  for (int step = 0; step < m; ++step) {
    derivatives(net, params, s, u, v, ku, kv);
    for (int i = 0; i < n; ++i) {
      su[i] = ku[i];
      sv[i] = kv[i];
      ut[i] = u[i] + 0.5 * h * ku[i];
      vt[i] = v[i] + 0.5 * h * kv[i];
    }
    derivatives(net, params, s, ut, vt, ku, kv);
    for (int i = 0; i < n; ++i) {
      su[i] += 2.0 * ku[i];
      sv[i] += 2.0 * kv[i];
      ut[i] = u[i] + 0.5 * h * ku[i];
      vt[i] = v[i] + 0.5 * h * kv[i];
    }
    derivatives(net, params, s, ut, vt, ku, kv);
    for (int i = 0; i < n; ++i) {
      su[i] += 2.0 * ku[i];
      sv[i] += 2.0 * kv[i];
      ut[i] = u[i] + h * ku[i];
      vt[i] = v[i] + h * kv[i];
    }
    derivatives(net, params, s, ut, vt, ku, kv);
    for (int i = 0; i < n; ++i) {
      u[i] += h / 6.0 * (su[i] + ku[i]);
      v[i] += h / 6.0 * (sv[i] + kv[i]);
    }
  }
  bool bounded = true;
  for (int i = 0; i < n; ++i) {
    st.y[static_cast<std::size_t>(i)] = std::max(u[i], 0.0);
    bounded = bounded && std::fabs(u[i]) <= kBoundedState;  // false for NaN too
  }
  st.bounded = st.bounded && bounded;
  st.time += dt;
}

void joint_signals(const Network& net, const OscillatorState& st, JointSignals& theta) {
  for (auto& leg : theta) leg.fill(0.0);
  const int nj = net.evolved_joints;
  for (int leg = 0; leg < kLegs; ++leg) {
    for (int j = 0; j < nj; ++j) {
      const int b = net.joint_begin[static_cast<std::size_t>(leg * nj + j)];
      const int e = net.joint_begin[static_cast<std::size_t>(leg * nj + j + 1)];
      double sum = 0.0;
      for (int i = b; i < e; ++i) sum += net.op[static_cast<std::size_t>(i)] * st.y[static_cast<std::size_t>(i)];
      theta[static_cast<std::size_t>(leg)][static_cast<std::size_t>(j)] = sum;
    }
  }
}

void run_open_loop(const Network& net, const CpgParams& params, long samples, double dt,
                   const std::function<void(long k, const OscillatorState& state, const JointSignals& theta)>& row) {
  OscillatorState state;
  state.reset(net, params);
  const SensorInputs sensors{};  // open loop
  JointSignals theta{};
  joint_signals(net, state, theta);
  row(0, state, theta);
  for (long k = 1; k <= samples; ++k) {
    oscillator_step(net, params, sensors, dt, state);
    joint_signals(net, state, theta);
    row(k, state, theta);
  }
}

}  // namespace quadevo
