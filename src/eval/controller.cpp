#include "eval/controller.hpp"

namespace quadevo {

NetworkController::NetworkController(const CpgParams& cpg, const JointMapParams& joint_map, const JointAngles& stance,
                                     double control_dt)
    : cpg_(cpg), joint_map_(joint_map), stance_(stance), dt_(control_dt) {}

void NetworkController::reset() { state_.reset(*net_, cpg_); }

void NetworkController::step(const SensorInputs& inputs, const JointAngles&, JointAngles& targets) {
  oscillator_step(*net_, cpg_, inputs, dt_, state_);
  joint_signals(*net_, state_, theta_);
  map_joint_targets(*net_, theta_, joint_map_, stance_, targets);
}

void NetworkController::trace_columns(std::vector<std::string>& columns) const {
  for (int i = 0; i < net_->neuron_count(); ++i) columns.push_back(net_->neuron_name(i) + ".y");
}

void NetworkController::trace_values(std::vector<double>& row) const {
  row.insert(row.end(), state_.y.begin(), state_.y.end());
}

}  // namespace quadevo
