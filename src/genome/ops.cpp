#include "genome/ops.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/files.hpp"
#include "cpg/network.hpp"
#include "genome/names.hpp"

// The rules these operators follow are written down in docs/model.md,
// section "Genome and symmetric expansion".
namespace quadevo {

namespace {

constexpr int kLegRelations = 4;

std::size_t idx(int i) { return static_cast<std::size_t>(i); }

// joints_max, capped by the four physical joints a leg can evolve.
int effective_joints_max(const GenomeLimits& limits) { return std::min(limits.joints_max, kMaxEvolvedJoints); }

void check_limits(const GenomeLimits& limits) {
  if (limits.joints_min < 1 || limits.joints_min > effective_joints_max(limits))
    throw std::invalid_argument("GenomeLimits: joints_min..joints_max must lie within 1..4");
  if (limits.neurons_min < 1 || limits.neurons_min > limits.neurons_max)
    throw std::invalid_argument("GenomeLimits: neurons_min..neurons_max must be a non-empty range from 1");
  if (!(limits.weight_min <= limits.weight_max) || !(limits.sensor_min <= limits.sensor_max))
    throw std::invalid_argument("GenomeLimits: weight ranges must be ordered");
}

bool is_self(const MotorSynapse& s, int joint, int neuron) {
  return s.leg == LegRelation::kSame && s.joint == joint && s.neuron == neuron;
}

bool same_source(const MotorSynapse& a, const MotorSynapse& b) {
  return a.leg == b.leg && a.joint == b.joint && a.neuron == b.neuron;
}

// Uniform over {+1, -1, 0}.
int random_op(Rng& rng) {
  static constexpr int kOps[3] = {1, -1, 0};
  return kOps[rng.below(3)];
}

// Operators of a new joint's `count` neurons: uniform over {+,-,0}, redrawn
// as a whole while they are all 0 (a joint of 0s never moves), i.e. uniform
// over the 3^count - 1 operator vectors that are not all 0.
std::vector<NeuronNode> random_joint_structure(Rng& rng, int count) {
  std::vector<NeuronNode> neurons(idx(count));
  for (;;) {
    bool any_nonzero = false;
    for (auto& n : neurons) {
      n.op = random_op(rng);
      any_nonzero = any_nonzero || n.op != 0;
    }
    if (any_nonzero) return neurons;
  }
}

// New synapses for neuron (joint, neuron) of `g`, whose structure (joint and
// neuron counts) is final. Candidate motor sources are visited in the order
// (relation, joint, neuron); each exists with probability motor_density,
// except that the other neurons of the own joint on the same leg always
// exist (the classic mutual inhibition). Each of the 6 sensor sources exists
// with probability sensor_density. Weights are uniform in their ranges.
void randomize_synapses(Rng& rng, Genome& g, int joint, int neuron, const GenomeLimits& limits) {
  std::vector<MotorSynapse> motor;
  for (int rel = 0; rel < kLegRelations; ++rel) {
    for (int jj = 0; jj < g.joint_count(); ++jj) {
      const int count = static_cast<int>(g.joints[idx(jj)].neurons.size());
      for (int kk = 0; kk < count; ++kk) {
        const MotorSynapse candidate{static_cast<LegRelation>(rel), jj, kk, 0.0};
        if (is_self(candidate, joint, neuron)) continue;
        const bool mutual_inhibition = rel == static_cast<int>(LegRelation::kSame) && jj == joint;
        if (!mutual_inhibition && !rng.chance(limits.motor_density)) continue;
        MotorSynapse s = candidate;
        s.weight = rng.uniform(limits.weight_min, limits.weight_max);
        motor.push_back(s);
      }
    }
  }
  std::vector<SensorSynapse> sensory;
  for (int src = 0; src < kSensorSources; ++src) {
    if (!rng.chance(limits.sensor_density)) continue;
    sensory.push_back({static_cast<SensorSource>(src), rng.uniform(limits.sensor_min, limits.sensor_max)});
  }
  auto& node = g.joints[idx(joint)].neurons[idx(neuron)];
  node.motor = std::move(motor);
  node.sensory = std::move(sensory);
}

void randomize_joint_synapses(Rng& rng, Genome& g, int joint, const GenomeLimits& limits) {
  const int count = static_cast<int>(g.joints[idx(joint)].neurons.size());
  for (int k = 0; k < count; ++k) randomize_synapses(rng, g, joint, k, limits);
}

int random_neuron_count(Rng& rng, const GenomeLimits& limits) {
  return rng.range(limits.neurons_min, limits.neurons_max);
}

// Remove joint `joint`: synapses from it are dropped, synapses from later
// joints are renumbered so that they still name the same neurons.
void remove_joint(Genome& g, int joint) {
  g.joints.erase(g.joints.begin() + joint);
  for (auto& j : g.joints) {
    for (auto& n : j.neurons) {
      std::erase_if(n.motor, [joint](const MotorSynapse& s) { return s.joint == joint; });
      for (auto& s : n.motor)
        if (s.joint > joint) --s.joint;
    }
  }
}

// The relabeling that moves the address `from` onto `to` (and `to` onto
// `from`), applied to the synapse sources of a transferred subtree, so that
// its wiring to its own joint (and, for a neuron, to itself on other legs and
// to its siblings) travels with it. It is a permutation of addresses, so it
// never merges two distinct sources; it is the identity when from == to.
void relabel_sources(std::vector<MotorSynapse>& motor, NodeRef from, NodeRef to) {
  for (auto& s : motor) {
    if (s.joint == from.joint)
      s.joint = to.joint;
    else if (s.joint == to.joint)
      s.joint = from.joint;
    if (!from.is_joint() && s.joint == to.joint) {
      if (s.neuron == from.neuron)
        s.neuron = to.neuron;
      else if (s.neuron == to.neuron)
        s.neuron = from.neuron;
    }
  }
}

std::string text(double v) { return format_double(v); }

std::string range_text(int lo, int hi) { return std::to_string(lo) + ".." + std::to_string(hi); }

std::string interval_text(double lo, double hi) { return "a finite value in [" + text(lo) + ", " + text(hi) + "]"; }

bool in_interval(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

std::vector<NodeRef> enumerate_nodes(const Genome& g) {
  std::vector<NodeRef> nodes;
  for (int j = 0; j < g.joint_count(); ++j) {
    nodes.push_back({j, -1});
    const int count = static_cast<int>(g.joints[idx(j)].neurons.size());
    for (int k = 0; k < count; ++k) nodes.push_back({j, k});
  }
  return nodes;
}

Genome random_genome(Rng& rng, const GenomeLimits& limits, std::optional<int> joints,
                     std::optional<int> neurons_per_joint) {
  check_limits(limits);
  if (joints && (*joints < limits.joints_min || *joints > effective_joints_max(limits)))
    throw std::invalid_argument("random_genome: joints outside the limits");
  if (neurons_per_joint && (*neurons_per_joint < limits.neurons_min || *neurons_per_joint > limits.neurons_max))
    throw std::invalid_argument("random_genome: neurons_per_joint outside the limits");

  Genome g;
  const int joint_count = joints ? *joints : rng.range(limits.joints_min, effective_joints_max(limits));
  // First the structure (counts and operators), since synapses may come from
  // any joint; then the synapses.
  for (int j = 0; j < joint_count; ++j) {
    const int count = neurons_per_joint ? *neurons_per_joint : random_neuron_count(rng, limits);
    g.joints.push_back({random_joint_structure(rng, count)});
  }
  for (int j = 0; j < joint_count; ++j) randomize_joint_synapses(rng, g, j, limits);
  return g;
}

void mutate_node(Rng& rng, Genome& g, NodeRef node, const GenomeLimits& limits) {
  check_limits(limits);
  if (node.joint < 0 || node.joint >= g.joint_count()) throw std::invalid_argument("mutate_node: no such joint");
  if (node.is_joint()) {
    // One draw picks the variant, each with probability 1/3:
    //  0: remove the joint (if above joints_min; otherwise variant 2);
    //  1: regenerate the joint and append a new random joint (the append is
    //     skipped at joints_max);
    //  2: regenerate the joint only.
    const auto variant = rng.below(3);
    if (variant == 0 && g.joint_count() > limits.joints_min) {
      remove_joint(g, node.joint);
    } else {
      g.joints[idx(node.joint)].neurons = random_joint_structure(rng, random_neuron_count(rng, limits));
      const bool append = variant == 1 && g.joint_count() < effective_joints_max(limits);
      if (append) g.joints.push_back({random_joint_structure(rng, random_neuron_count(rng, limits))});
      randomize_joint_synapses(rng, g, node.joint, limits);
      if (append) randomize_joint_synapses(rng, g, g.joint_count() - 1, limits);
    }
  } else {
    if (node.neuron >= static_cast<int>(g.joints[idx(node.joint)].neurons.size()))
      throw std::invalid_argument("mutate_node: no such neuron");
    // The operator stays: it belongs to the joint node (paper Section III-A),
    // so it changes only with a joint mutation.
    randomize_synapses(rng, g, node.joint, node.neuron, limits);
  }
  repair(g, limits);
}

void perturb_neuron(Rng& rng, Genome& g, NodeRef neuron, double sigma, const GenomeLimits& limits) {
  check_limits(limits);
  if (neuron.is_joint() || neuron.joint < 0 || neuron.joint >= g.joint_count() ||
      neuron.neuron >= static_cast<int>(g.joints[idx(neuron.joint)].neurons.size()))
    throw std::invalid_argument("perturb_neuron: no such neuron");
  if (!(sigma > 0.0)) throw std::invalid_argument("perturb_neuron: sigma must be > 0");
  auto& node = g.joints[idx(neuron.joint)].neurons[idx(neuron.neuron)];
  const double motor_step = sigma * (limits.weight_max - limits.weight_min);
  const double sensor_step = sigma * (limits.sensor_max - limits.sensor_min);
  for (auto& s : node.motor)
    s.weight = std::clamp(s.weight + motor_step * rng.normal(), limits.weight_min, limits.weight_max);
  for (auto& s : node.sensory)
    s.weight = std::clamp(s.weight + sensor_step * rng.normal(), limits.sensor_min, limits.sensor_max);
}

void transfer_subtree(const Genome& src, NodeRef from, Genome& dst, NodeRef to, const GenomeLimits& limits) {
  if (from.is_joint() != to.is_joint()) throw std::invalid_argument("transfer_subtree: node kinds differ");
  if (from.joint < 0 || from.joint >= src.joint_count()) throw std::invalid_argument("transfer_subtree: no such source joint");
  if (!from.is_joint() && from.neuron >= static_cast<int>(src.joints[idx(from.joint)].neurons.size()))
    throw std::invalid_argument("transfer_subtree: no such source neuron");
  if (dst.joints.empty()) throw std::invalid_argument("transfer_subtree: destination has no joints");

  // A destination node that does not exist is clamped to the nearest one.
  to.joint = std::clamp(to.joint, 0, dst.joint_count() - 1);
  auto& dst_joint = dst.joints[idx(to.joint)];
  if (from.is_joint()) {
    dst_joint.neurons = src.joints[idx(from.joint)].neurons;
    for (auto& n : dst_joint.neurons) relabel_sources(n.motor, from, to);
  } else {
    if (dst_joint.neurons.empty()) throw std::invalid_argument("transfer_subtree: destination joint has no neurons");
    to.neuron = std::clamp(to.neuron, 0, static_cast<int>(dst_joint.neurons.size()) - 1);
    auto& target = dst_joint.neurons[idx(to.neuron)];
    const auto& source = src.joints[idx(from.joint)].neurons[idx(from.neuron)];
    // The synapses travel; the operator stays with the destination's joint.
    target.motor = source.motor;
    target.sensory = source.sensory;
    relabel_sources(target.motor, from, to);
  }
  repair(dst, limits);
}

void repair(Genome& g, const GenomeLimits& limits) {
  // Structure first: counts above the maxima are cut (counts below the minima
  // cannot be repaired without randomness and are left to validate()).
  if (g.joint_count() > effective_joints_max(limits)) g.joints.resize(idx(std::max(effective_joints_max(limits), 0)));
  for (auto& j : g.joints)
    if (static_cast<int>(j.neurons.size()) > limits.neurons_max) j.neurons.resize(idx(std::max(limits.neurons_max, 0)));

  for (int j = 0; j < g.joint_count(); ++j) {
    auto& neurons = g.joints[idx(j)].neurons;
    for (int k = 0; k < static_cast<int>(neurons.size()); ++k) {
      auto& n = neurons[idx(k)];
      n.op = std::clamp(n.op, -1, 1);

      std::vector<MotorSynapse> motor;
      for (const auto& s : n.motor) {
        const int rel = static_cast<int>(s.leg);
        if (rel < 0 || rel >= kLegRelations) continue;
        if (s.joint < 0 || s.joint >= g.joint_count()) continue;
        if (s.neuron < 0 || s.neuron >= static_cast<int>(g.joints[idx(s.joint)].neurons.size())) continue;
        if (is_self(s, j, k) || !std::isfinite(s.weight)) continue;
        if (std::any_of(motor.begin(), motor.end(), [&](const MotorSynapse& m) { return same_source(m, s); }))
          continue;
        MotorSynapse kept = s;
        kept.weight = std::clamp(kept.weight, limits.weight_min, limits.weight_max);
        motor.push_back(kept);
      }
      n.motor = std::move(motor);

      std::vector<SensorSynapse> sensory;
      for (const auto& s : n.sensory) {
        const int src = static_cast<int>(s.source);
        if (src < 0 || src >= kSensorSources || !std::isfinite(s.weight)) continue;
        if (std::any_of(sensory.begin(), sensory.end(), [&](const SensorSynapse& m) { return m.source == s.source; }))
          continue;
        sensory.push_back({s.source, std::clamp(s.weight, limits.sensor_min, limits.sensor_max)});
      }
      n.sensory = std::move(sensory);
    }
  }
}

std::optional<std::string> validate(const Genome& g, const GenomeLimits& limits) {
  auto fail = [](const std::string& path, const std::string& expected, const std::string& got) {
    return std::optional<std::string>(path + ": expected " + expected + ", got " + got);
  };
  const int jmax = effective_joints_max(limits);
  if (g.joint_count() < limits.joints_min || g.joint_count() > jmax)
    return fail("joints", range_text(limits.joints_min, jmax) + " joints", std::to_string(g.joint_count()));

  for (int j = 0; j < g.joint_count(); ++j) {
    const auto& neurons = g.joints[idx(j)].neurons;
    const std::string jpath = "joints[" + std::to_string(j) + "].neurons";
    const int count = static_cast<int>(neurons.size());
    if (count < limits.neurons_min || count > limits.neurons_max)
      return fail(jpath, range_text(limits.neurons_min, limits.neurons_max) + " neurons", std::to_string(count));
  }

  for (int j = 0; j < g.joint_count(); ++j) {
    const auto& neurons = g.joints[idx(j)].neurons;
    for (int k = 0; k < static_cast<int>(neurons.size()); ++k) {
      const auto& n = neurons[idx(k)];
      const std::string npath = "joints[" + std::to_string(j) + "].neurons[" + std::to_string(k) + "]";
      if (n.op < -1 || n.op > 1) return fail(npath + ".op", "+1, -1 or 0", std::to_string(n.op));

      for (int m = 0; m < static_cast<int>(n.motor.size()); ++m) {
        const auto& s = n.motor[idx(m)];
        const std::string mpath = npath + ".motor[" + std::to_string(m) + "]";
        const int rel = static_cast<int>(s.leg);
        if (rel < 0 || rel >= kLegRelations)
          return fail(mpath + ".leg", "a leg relation 0..3", std::to_string(rel));
        if (s.joint < 0 || s.joint >= g.joint_count())
          return fail(mpath + ".joint", range_text(0, g.joint_count() - 1), std::to_string(s.joint));
        const int src_count = static_cast<int>(g.joints[idx(s.joint)].neurons.size());
        if (s.neuron < 0 || s.neuron >= src_count)
          return fail(mpath + ".neuron", range_text(0, src_count - 1), std::to_string(s.neuron));
        if (is_self(s, j, k))
          return fail(mpath, "a source other than the neuron itself", "a self-synapse (same leg, joint " +
                                                                           std::to_string(j) + ", neuron " +
                                                                           std::to_string(k) + ")");
        for (int p = 0; p < m; ++p)
          if (same_source(n.motor[idx(p)], s))
            return fail(mpath, "a source not used by another motor synapse of this neuron",
                        std::string("the source of motor[") + std::to_string(p) + "] (" + leg_relation_name(s.leg) +
                            ", joint " + std::to_string(s.joint) + ", neuron " + std::to_string(s.neuron) + ")");
        if (!in_interval(s.weight, limits.weight_min, limits.weight_max))
          return fail(mpath + ".weight", interval_text(limits.weight_min, limits.weight_max), text(s.weight));
      }

      for (int m = 0; m < static_cast<int>(n.sensory.size()); ++m) {
        const auto& s = n.sensory[idx(m)];
        const std::string spath = npath + ".sensory[" + std::to_string(m) + "]";
        const int src = static_cast<int>(s.source);
        if (src < 0 || src >= kSensorSources)
          return fail(spath + ".source", "a sensor source 0..5", std::to_string(src));
        for (int p = 0; p < m; ++p)
          if (n.sensory[idx(p)].source == s.source)
            return fail(spath + ".source", "a source not used by another sensory synapse of this neuron",
                        "the source of sensory[" + std::to_string(p) + "]");
        if (!in_interval(s.weight, limits.sensor_min, limits.sensor_max))
          return fail(spath + ".weight", interval_text(limits.sensor_min, limits.sensor_max), text(s.weight));
      }
    }
  }
  return std::nullopt;
}

}  // namespace quadevo
