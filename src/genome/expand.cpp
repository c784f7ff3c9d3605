#include "genome/expand.hpp"

#include <stdexcept>

namespace quadevo {

int Genome::neurons_per_leg() const {
  int n = 0;
  for (const auto& j : joints) n += static_cast<int>(j.neurons.size());
  return n;
}

std::string Genome::neurons_per_joint_text() const {
  std::string s;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (j) s += ';';
    s += std::to_string(joints[j].neurons.size());
  }
  return s;
}

Network expand(const Genome& g) {
  Network net;
  const int nj = g.joint_count();
  if (nj > kMaxEvolvedJoints) throw std::invalid_argument("expand: more than 4 joints");
  net.evolved_joints = nj;
  net.neurons_per_leg = g.neurons_per_leg();
  const int per_leg = net.neurons_per_leg;

  // Local index of the first neuron of each joint within a leg.
  std::vector<int> first(static_cast<std::size_t>(nj) + 1, 0);
  for (int j = 0; j < nj; ++j)
    first[static_cast<std::size_t>(j) + 1] =
        first[static_cast<std::size_t>(j)] + static_cast<int>(g.joints[static_cast<std::size_t>(j)].neurons.size());

  const int n = kLegs * per_leg;
  net.op.reserve(static_cast<std::size_t>(n));
  net.joint_begin.push_back(0);
  for (int leg = 0; leg < kLegs; ++leg) {
    for (int j = 0; j < nj; ++j) {
      for (const auto& neuron : g.joints[static_cast<std::size_t>(j)].neurons) {
        net.op.push_back(static_cast<std::int8_t>(neuron.op));
        net.leg.push_back(static_cast<std::int16_t>(leg));
        net.joint.push_back(static_cast<std::int16_t>(j));
      }
      net.joint_begin.push_back(static_cast<int>(net.op.size()));
    }
  }

  net.motor_begin.push_back(0);
  net.sensor_begin.push_back(0);
  for (int leg = 0; leg < kLegs; ++leg) {
    for (int j = 0; j < nj; ++j) {
      for (const auto& neuron : g.joints[static_cast<std::size_t>(j)].neurons) {
        for (const auto& syn : neuron.motor) {
          // A dangling source would silently read another joint's neuron (or
          // out of bounds); validate() rejects it, this guards unvalidated input.
          const int rel_leg = static_cast<int>(syn.leg);
          if (rel_leg < 0 || rel_leg >= kLegs || syn.joint < 0 || syn.joint >= nj || syn.neuron < 0 ||
              syn.neuron >= first[static_cast<std::size_t>(syn.joint) + 1] - first[static_cast<std::size_t>(syn.joint)])
            throw std::invalid_argument("expand: motor synapse source does not exist");
          const int src_leg = leg ^ static_cast<int>(syn.leg);
          const int src = src_leg * per_leg + first[static_cast<std::size_t>(syn.joint)] + syn.neuron;
          net.motor_src.push_back(src);
          net.motor_weight.push_back(syn.weight);
          net.motor_gain.push_back(syn.weight * net.op[static_cast<std::size_t>(src)]);
        }
        net.motor_begin.push_back(static_cast<int>(net.motor_src.size()));
        for (const auto& syn : neuron.sensory) {
          const int rel = static_cast<int>(syn.source);
          if (rel < 0 || rel >= kSensorSources) throw std::invalid_argument("expand: unknown sensor source");
          if (rel == static_cast<int>(SensorSource::kPitch)) {
            net.sensor_src.push_back(kPitch);
            net.sensor_weight.push_back(syn.weight);
          } else if (rel == static_cast<int>(SensorSource::kRoll)) {
            net.sensor_src.push_back(kRoll);
            net.sensor_weight.push_back(is_right(leg) ? -syn.weight : syn.weight);
          } else {
            // kOwnFoot.. kDiagonalFoot are relations 0..3 in LegRelation order.
            const int foot_leg = leg ^ (rel - static_cast<int>(SensorSource::kOwnFoot));
            net.sensor_src.push_back(kContact0 + foot_leg);
            net.sensor_weight.push_back(syn.weight);
          }
        }
        net.sensor_begin.push_back(static_cast<int>(net.sensor_src.size()));
      }
    }
  }
  net.check();
  return net;
}

}  // namespace quadevo
