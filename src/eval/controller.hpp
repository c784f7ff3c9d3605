#pragma once
// What the one control loop (EpisodeRunner, eval/episode.hpp) runs: a
// Controller turns what the robot reads at one control sample into the 16
// joint targets. The evolved network (NetworkController, below) and the
// adaptive controller (adapt/controller.hpp) both implement it. step() must
// not allocate: the loop runs for every evaluation of an evolution.
#include <string>
#include <vector>

#include "body/legs.hpp"
#include "cpg/joint_map.hpp"
#include "cpg/network.hpp"
#include "cpg/oscillator.hpp"
#include "cpg/params.hpp"

namespace quadevo {

// Extra columns of a trace row (eval/episode.hpp's TraceRecorder): the names
// once, the values of the current sample at every sample.
class TraceColumns {
 public:
  virtual ~TraceColumns() = default;
  virtual void trace_columns(std::vector<std::string>& columns) const = 0;
  virtual void trace_values(std::vector<double>& row) const = 0;
};

class Controller : public TraceColumns {
 public:
  // Start of an episode.
  virtual void reset() = 0;
  // One control sample. `inputs` are the 6 sensor inputs as the controller
  // reads them, after the reality gap: inputs[kPitch] and inputs[kRoll] in
  // rad, inputs[kContact0 + leg] 0 or 1 (the perturbed foot contacts);
  // `measured` are the joint encoders at the same instant. Writes `targets`.
  virtual void step(const SensorInputs& inputs, const JointAngles& measured, JointAngles& targets) = 0;
  // Whether the controller's inner state stayed bounded since reset()
  // (OscillatorState::bounded): only then may its episode's score stand for
  // another genome of the same phenotype (genome/phenotype.hpp).
  virtual bool bounded() const { return true; }
  // A trace row ends with the controller's own columns; none by default.
  void trace_columns(std::vector<std::string>&) const override {}
  void trace_values(std::vector<double>&) const override {}
};

// One expanded network: sensors -> oscillator (eqs. 1-3) -> joint signals
// (eq. 4) -> joint targets (eqs. 5-8). Its trace columns are every neuron's y.
class NetworkController final : public Controller {
 public:
  NetworkController(const CpgParams& cpg, const JointMapParams& joint_map, const JointAngles& stance, double control_dt);

  // The network the next episodes run; it is kept by reference and must outlive them.
  void set_network(const Network& net) { net_ = &net; }

  void reset() override;
  void step(const SensorInputs& inputs, const JointAngles& measured, JointAngles& targets) override;
  bool bounded() const override { return state_.bounded; }
  void trace_columns(std::vector<std::string>& columns) const override;
  void trace_values(std::vector<double>& row) const override;

 private:
  const Network* net_ = nullptr;
  CpgParams cpg_;
  JointMapParams joint_map_;
  JointAngles stance_{};
  double dt_ = 0.01;
  OscillatorState state_;
  JointSignals theta_{};
};

}  // namespace quadevo
