#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "common/counting_allocator.hpp"
#include "core/error.hpp"
#include "cpg/oscillator.hpp"
#include "genome/expand.hpp"


namespace quadevo {
namespace {

// One joint with two '+' neurons that inhibit each other with weight a.
Genome pair_genome(double a) {
  Genome g;
  JointNode joint;
  NeuronNode n0, n1;
  n0.op = 1;
  n1.op = 1;
  n0.motor.push_back({LegRelation::kSame, 0, 1, a});
  n1.motor.push_back({LegRelation::kSame, 0, 0, a});
  joint.neurons = {n0, n1};
  g.joints = {joint};
  return g;
}

struct Wave {
  double period = 0.0;     // s
  double amplitude = 0.0;  // max of y0 - y1 over the second half
};

// Period from upward zero crossings of y0 - y1 over the second half, interpolated.
Wave measure(const std::vector<double>& signal, double dt) {
  std::vector<double> crossings;
  const std::size_t start = signal.size() / 2;
  Wave w;
  for (std::size_t k = start; k + 1 < signal.size(); ++k) {
    w.amplitude = std::max(w.amplitude, signal[k]);
    if (signal[k] < 0.0 && signal[k + 1] >= 0.0)
      crossings.push_back((static_cast<double>(k) + signal[k] / (signal[k] - signal[k + 1])) * dt);
  }
  if (crossings.size() >= 2)
    w.period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  return w;
}

// Independent reference: forward Euler of eqs. 1-3 for a pair, tiny step.
std::vector<double> reference_pair(const CpgParams& p, double a, double u_init0, double u_init1,
                                   double seconds, double sample_dt) {
  const double h = 1e-5;
  double u[2] = {u_init0, u_init1}, v[2] = {0.0, 0.0};
  std::vector<double> out;
  const long steps_per_sample = std::lround(sample_dt / h);
  const long samples = std::lround(seconds / sample_dt);
  for (long s = 0; s <= samples; ++s) {
    out.push_back(std::max(u[0], 0.0) - std::max(u[1], 0.0));
    for (long k = 0; k < steps_per_sample; ++k) {
      const double y0 = std::max(u[0], 0.0), y1 = std::max(u[1], 0.0);
      const double du0 = (p.u0 - u[0] - a * y1 - p.b * v[0]) * p.tau_f / p.tau;
      const double du1 = (p.u0 - u[1] - a * y0 - p.b * v[1]) * p.tau_f / p.tau;
      const double dv0 = (y0 - v[0]) * p.tau_f / p.tau_adapt;
      const double dv1 = (y1 - v[1]) * p.tau_f / p.tau_adapt;
      u[0] += h * du0;
      u[1] += h * du1;
      v[0] += h * dv0;
      v[1] += h * dv1;
    }
  }
  return out;
}

std::vector<double> simulate_leg0(const Network& net, const CpgParams& p, double seconds, double dt,
                                  OscillatorState& st) {
  st.reset(net, p);
  std::vector<double> out;
  const SensorInputs s{};
  const long samples = std::lround(seconds / dt);
  for (long k = 0; k <= samples; ++k) {
    out.push_back(st.y[0] - st.y[1]);
    oscillator_step(net, p, s, dt, st);
  }
  return out;
}

TEST(Oscillator, PairMatchesIndependentSolution) {
  const CpgParams p;
  const double a = 2.0;
  const Network net = expand(pair_genome(a));
  OscillatorState st;
  const auto ours = simulate_leg0(net, p, 20.0, 0.01, st);
  const auto ref = reference_pair(p, a, initial_inner_state(0, p), initial_inner_state(1, p), 20.0, 0.01);
  const Wave w_ours = measure(ours, 0.01), w_ref = measure(ref, 0.01);
  ASSERT_GT(w_ref.period, 0.5);  // the default parameters oscillate (about 1.1 s)
  EXPECT_NEAR(w_ours.period, w_ref.period, 0.01 * w_ref.period);
  EXPECT_NEAR(w_ours.amplitude, w_ref.amplitude, 0.01 * w_ref.amplitude);
  EXPECT_GT(w_ours.amplitude, 0.3);
}

TEST(Oscillator, FrequencyFactorScalesPeriod) {
  CpgParams p;
  const Network net = expand(pair_genome(2.0));
  OscillatorState st;
  const double base = measure(simulate_leg0(net, p, 20.0, 0.01, st), 0.01).period;
  p.tau_f = 2.0;
  const double fast = measure(simulate_leg0(net, p, 20.0, 0.01, st), 0.01).period;
  EXPECT_NEAR(fast, base / 2.0, 0.02 * base);
}

TEST(Oscillator, WeakInhibitionSettlesToFixedPoint) {
  // Matsuoka: a pair oscillates only for 1 + tau/tau' < a < 1 + b.
  const CpgParams p;
  const double a = 0.5;
  const Network net = expand(pair_genome(a));
  OscillatorState st;
  simulate_leg0(net, p, 30.0, 0.01, st);
  const double fixed = p.u0 / (1.0 + a + p.b);  // u = v = y at rest
  EXPECT_NEAR(st.u[0], fixed, 1e-6);
  EXPECT_NEAR(st.u[1], fixed, 1e-6);
  EXPECT_NEAR(st.v[0], fixed, 1e-6);
}

// A flexor/extensor pair: operators (+, -), mutual weight a.
Genome flexor_extensor_genome(double a) {
  Genome g = pair_genome(a);
  g.joints[0].neurons[1].op = -1;
  return g;
}

TEST(Oscillator, PaperCouplingLetsAMinusSourceExcite) {
  // Eq. 1 as written: n0 reads n1 through w * J = -2, i.e. it is excited, and
  // the pair does not alternate: it is not the independent pair's wave.
  const CpgParams p;  // coupling = paper
  ASSERT_EQ(p.coupling, CouplingMode::kPaper);
  const Network net = expand(flexor_extensor_genome(2.0));
  OscillatorState st;
  const Wave w = measure(simulate_leg0(net, p, 20.0, 0.01, st), 0.01);
  const Wave ref = measure(reference_pair(p, 2.0, initial_inner_state(0, p), initial_inner_state(1, p), 20.0, 0.01), 0.01);
  EXPECT_FALSE(std::fabs(w.period - ref.period) < 0.01 * ref.period && std::fabs(w.amplitude - ref.amplitude) < 0.01 * ref.amplitude)
      << "period " << w.period << " amplitude " << w.amplitude;
}

TEST(Oscillator, InhibitoryCouplingMakesFlexorExtensorPairsOscillate) {
  // J only in eq. 4: the (+, -) pair inhibits mutually like Matsuoka's pair
  // and matches the independent solution; its joint signal swings both ways.
  CpgParams p;
  p.coupling = CouplingMode::kInhibitory;
  const Network net = expand(flexor_extensor_genome(2.0));
  OscillatorState st;
  const auto ours = simulate_leg0(net, p, 20.0, 0.01, st);
  const Wave w = measure(ours, 0.01);
  const Wave ref = measure(reference_pair(p, 2.0, initial_inner_state(0, p), initial_inner_state(1, p), 20.0, 0.01), 0.01);
  ASSERT_GT(ref.period, 0.5);
  EXPECT_NEAR(w.period, ref.period, 0.01 * ref.period);
  EXPECT_NEAR(w.amplitude, ref.amplitude, 0.01 * ref.amplitude);
  // Theta = y0 - y1 (eq. 4 with J = +1, -1) takes both signs.
  JointSignals theta{};
  double lo = 0.0, hi = 0.0;
  st.reset(net, p);
  for (int k = 0; k < 2000; ++k) {
    oscillator_step(net, p, SensorInputs{}, 0.01, st);
    joint_signals(net, st, theta);
    if (k > 1000) {
      lo = std::min(lo, theta[0][0]);
      hi = std::max(hi, theta[0][0]);
    }
  }
  EXPECT_LT(lo, -0.3);
  EXPECT_GT(hi, 0.3);
}

TEST(Oscillator, CouplingModesAgreeWhenEveryOperatorIsPlus) {
  // With J = +1 everywhere w * J = w: both readings give the same bits.
  CpgParams paper, inhibitory;
  inhibitory.coupling = CouplingMode::kInhibitory;
  const Network net = expand(pair_genome(2.0));
  OscillatorState a, b;
  EXPECT_EQ(simulate_leg0(net, paper, 5.0, 0.01, a), simulate_leg0(net, inhibitory, 5.0, 0.01, b));
}

TEST(Oscillator, CouplingNamesRoundTripAndBadOnesAreInputErrors) {
  for (CouplingMode m : {CouplingMode::kPaper, CouplingMode::kInhibitory}) EXPECT_EQ(parse_coupling(to_string(m), "t"), m);
  try {
    parse_coupling("excitatory", "cfg.toml: cpg.coupling");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cfg.toml: cpg.coupling"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"paper\" or \"inhibitory\""), std::string::npos) << e.what();
  }
}

TEST(Oscillator, MirroredLegsGiveMirroredSignalsUnderRoll) {
  // Couple legs across the body and feed roll: with a mirror-symmetric start,
  // the left leg under roll r must equal the right leg under roll -r.
  Genome g = pair_genome(2.0);
  g.joints[0].neurons[0].motor.push_back({LegRelation::kLateral, 0, 0, 0.7});
  g.joints[0].neurons[1].motor.push_back({LegRelation::kDiagonal, 0, 1, 0.4});
  g.joints[0].neurons[0].sensory.push_back({SensorSource::kRoll, 0.8});
  const Network net = expand(g);
  const CpgParams p;
  auto run = [&](double roll) {
    OscillatorState st;
    st.reset(net, p);
    for (int leg = 0; leg < kLegs; ++leg)
      for (int k = 0; k < 2; ++k) st.u[static_cast<std::size_t>(leg * 2 + k)] = 0.05 * (k + 1);
    SensorInputs s{};
    s[kRoll] = roll;
    std::vector<std::vector<double>> y(kLegs);
    for (int step = 0; step < 300; ++step) {
      oscillator_step(net, p, s, 0.01, st);
      for (int leg = 0; leg < kLegs; ++leg) y[static_cast<std::size_t>(leg)].push_back(st.y[static_cast<std::size_t>(leg * 2)]);
    }
    return y;
  };
  const auto plus = run(0.2), minus = run(-0.2);
  EXPECT_EQ(plus[kFrontLeft], minus[kFrontRight]);
  EXPECT_EQ(plus[kHindLeft], minus[kHindRight]);
  EXPECT_NE(plus[kFrontLeft], plus[kFrontRight]);  // roll really acts
}

TEST(Oscillator, JointSignalIsOperatorWeightedSum) {
  Genome g = pair_genome(2.0);
  g.joints[0].neurons[1].op = -1;
  const Network net = expand(g);
  OscillatorState st;
  st.reset(net, CpgParams{});
  st.y = {0.3, 0.1, 0, 0, 0.5, 0.0, 0.2, 0.2};
  JointSignals theta{};
  joint_signals(net, st, theta);
  EXPECT_DOUBLE_EQ(theta[0][0], 0.2);
  EXPECT_DOUBLE_EQ(theta[1][0], 0.0);
  EXPECT_DOUBLE_EQ(theta[2][0], 0.5);
  EXPECT_DOUBLE_EQ(theta[3][0], 0.0);
}

TEST(Oscillator, StepAllocatesNothing) {
  Genome g = pair_genome(2.0);
  g.joints.push_back(g.joints[0]);
  g.joints[1].neurons[0].motor = {{LegRelation::kSame, 1, 1, 2.0}, {LegRelation::kDiagonal, 0, 0, 1.0}};
  g.joints[1].neurons[1].motor = {{LegRelation::kSame, 1, 0, 2.0}};
  g.joints[1].neurons[1].sensory = {{SensorSource::kOwnFoot, 0.5}};
  const Network net = expand(g);
  OscillatorState st;
  st.reset(net, CpgParams{});
  SensorInputs s{};
  JointSignals theta{};
  const long before = test::heap_allocations();
  for (int k = 0; k < 1000; ++k) {
    s[kContact0] = (k / 50) % 2;
    oscillator_step(net, CpgParams{}, s, 0.01, st);
    joint_signals(net, st, theta);
  }
  EXPECT_EQ(test::heap_allocations() - before, 0);
}

TEST(Oscillator, Deterministic) {
  const Network net = expand(pair_genome(2.5));
  OscillatorState a, b;
  const auto x = simulate_leg0(net, CpgParams{}, 5.0, 0.01, a);
  const auto y = simulate_leg0(net, CpgParams{}, 5.0, 0.01, b);
  EXPECT_EQ(x, y);
}

}  // namespace
}  // namespace quadevo
