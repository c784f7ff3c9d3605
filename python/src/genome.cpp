// quadevo.Genome, quadevo.Network and quadevo.open_loop: a genome file loaded,
// checked and saved as the CLI does (genome/json.hpp), its network
// (genome/expand.hpp) and the network run open loop as `quadevo cpg` runs it.
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "cpg/network.hpp"
#include "cpg/oscillator.hpp"
#include "genome/expand.hpp"

namespace quadevo::python {

namespace {

PyGenome load_genome(const py::object& path, const py::object& config) {
  const ResolvedWorld resolved = resolve_world(world_flags_of(config), "genome check");
  PyGenome g;
  g.source = path_text(path);
  g.document = load_genome_document(g.source, resolved.limits);
  return g;
}

PyGenome genome_from_string(const std::string& text, const std::string& name, const py::object& config) {
  const ResolvedWorld resolved = resolve_world(world_flags_of(config), "genome check");
  PyGenome g;
  g.source = name;
  g.document = genome_document_from_text(text, name, resolved.limits);
  return g;
}

std::vector<int> neurons_per_joint(const Genome& g) {
  std::vector<int> n;
  for (const JointNode& j : g.joints) n.push_back(static_cast<int>(j.neurons.size()));
  return n;
}

std::vector<std::string> joint_names(int joints) {
  std::vector<std::string> names;
  for (int j = 0; j < joints; ++j) names.emplace_back(phys_joint_name(kEvolvedToPhys[static_cast<std::size_t>(j)]));
  return names;
}

// The network's state and joint signals every 0.01 s control sample, sensors 0.
py::dict open_loop(const py::object& genome, double seconds, const py::object& config, const std::optional<std::string>& coupling) {
  if (!(seconds > 0.0) || seconds > 1.0e6)
    throw_input_error("seconds", "", "a number of seconds in (0, 1e6]", format_double(seconds));
  WorldFlags flags = world_flags_of(config);
  flags.coupling = coupling;
  const ResolvedWorld resolved = resolve_world(flags, "cpg");
  const Network net = expand(genome_of(genome, resolved.limits));
  constexpr double kControlDt = 0.01;  // s, as `quadevo cpg`
  const long samples = std::lround(seconds / kControlDt);
  const auto rows = static_cast<py::ssize_t>(samples + 1);
  const auto n = static_cast<py::ssize_t>(net.neuron_count());
  const auto joints = static_cast<py::ssize_t>(net.evolved_joints);
  py::array_t<double> t(rows), y({rows, n}), theta({rows, static_cast<py::ssize_t>(kLegs), joints});
  double* t_out = t.mutable_data();
  double* y_out = y.mutable_data();
  double* theta_out = theta.mutable_data();
  {
    py::gil_scoped_release release;
    run_open_loop(net, resolved.world.cpg, samples, kControlDt,
                  [&](long k, const OscillatorState& state, const JointSignals& signals) {
                    t_out[k] = static_cast<double>(k) * kControlDt;
                    for (py::ssize_t i = 0; i < n; ++i) y_out[k * n + i] = state.y[static_cast<std::size_t>(i)];
                    for (int leg = 0; leg < kLegs; ++leg)
                      for (py::ssize_t j = 0; j < joints; ++j)
                        theta_out[(k * kLegs + leg) * joints + j] =
                            signals[static_cast<std::size_t>(leg)][static_cast<std::size_t>(j)];
                  });
  }
  std::vector<std::string> neuron_names;
  for (int i = 0; i < net.neuron_count(); ++i) neuron_names.push_back(net.neuron_name(i));
  py::dict out;
  out["t"] = t;
  out["y"] = y;
  out["theta"] = theta;
  out["neuron_names"] = neuron_names;
  out["joint_names"] = joint_names(net.evolved_joints);
  return out;
}

}  // namespace

Genome genome_of(const py::object& genome, const GenomeLimits& limits) {
  if (py::isinstance<PyGenome>(genome)) {
    const PyGenome& g = genome.cast<const PyGenome&>();
    return genome_from_json(genome_to_json(g.document.genome), g.source, limits);
  }
  return load_genome_file(path_text(genome), limits);
}

void bind_genome(py::module_& m) {
  py::class_<PyGenome>(m, "Genome",
                       "A genome (docs/formats.md): one leg's tree of joints, neurons and synapses. "
                       "Genome.load(path, config=None) checks it as the CLI does: against config's [genome] limits "
                       "when config is a file's, else against the structural maxima.")
      .def_static("load", &load_genome, py::arg("path"), py::arg("config") = py::none())
      .def_static("from_text", &genome_from_string, py::arg("text"), py::arg("name") = "<text>",
                  py::arg("config") = py::none(), "Parse genome JSON; `name` is what its errors name")
      .def("to_text", [](const PyGenome& g) { return genome_to_text(g.document.genome, g.document.meta); },
           "The genome file's text, meta included")
      .def("save",
           [](const PyGenome& g, const py::object& path) {
             write_file_atomic(path_text(path), genome_to_text(g.document.genome, g.document.meta));
           },
           py::arg("path"))
      .def("network", [](const PyGenome& g) { return expand(g.document.genome); }, "The expanded four-leg network")
      .def_property_readonly("source", [](const PyGenome& g) { return g.source; })
      .def_property_readonly("meta", [](const PyGenome& g) { return to_python(g.document.meta); },
                             "The file's meta object (e.g. the fitness evolve recorded), or None")
      .def_property_readonly("joints", [](const PyGenome& g) { return g.document.genome.joint_count(); },
                             "Evolved joints per leg")
      .def_property_readonly("joint_names", [](const PyGenome& g) { return joint_names(g.document.genome.joint_count()); })
      .def_property_readonly("neurons_per_joint", [](const PyGenome& g) { return neurons_per_joint(g.document.genome); })
      .def_property_readonly("neurons_per_leg", [](const PyGenome& g) { return g.document.genome.neurons_per_leg(); })
      .def("__eq__", [](const PyGenome& a, const PyGenome& b) { return a.document.genome == b.document.genome; })
      .def("__repr__", [](const PyGenome& g) {
        return "<quadevo.Genome " + g.document.genome.neurons_per_joint_text() + " from " + g.source + ">";
      });

  py::class_<Network>(m, "Network", "The expanded oscillator network on four legs (genome/expand.hpp)")
      .def_property_readonly("joints", [](const Network& n) { return n.evolved_joints; }, "Evolved joints per leg")
      .def_property_readonly("neurons_per_leg", [](const Network& n) { return n.neurons_per_leg; })
      .def_property_readonly("neurons", &Network::neuron_count, "Neurons on all four legs")
      .def_property_readonly("neurons_per_joint",
                             [](const Network& n) {
                               std::vector<int> per;
                               for (int j = 0; j < n.evolved_joints; ++j)
                                 per.push_back(n.joint_begin[static_cast<std::size_t>(j + 1)] -
                                               n.joint_begin[static_cast<std::size_t>(j)]);
                               return per;
                             })
      .def_property_readonly("neuron_names",
                             [](const Network& n) {
                               std::vector<std::string> names;
                               for (int i = 0; i < n.neuron_count(); ++i) names.push_back(n.neuron_name(i));
                               return names;
                             })
      .def_property_readonly("motor_synapses", &Network::motor_synapse_count, "On all four legs")
      .def_property_readonly("sensory_synapses", &Network::sensor_synapse_count, "On all four legs")
      .def_property_readonly("synapses", [](const Network& n) { return n.motor_synapse_count() + n.sensor_synapse_count(); })
      .def("cost",
           [](const Network& n, int substeps) {
             if (substeps < 1 || substeps > 1000) throw_input_error("substeps", "", "1..1000", std::to_string(substeps));
             const NetworkCost c = network_cost(n, substeps);
             const NetworkCost conventional = conventional_cost(substeps);
             py::dict out;
             out["neurons"] = c.neurons;
             out["synapses"] = c.synapses;
             out["multiply_adds"] = c.multiply_adds;
             out["conventional_multiply_adds"] = conventional.multiply_adds;
             return out;
           },
           py::arg("substeps") = 4, "Multiply-adds per 0.01 s control step, as `quadevo genome check` counts them");

  m.def("open_loop", &open_loop, py::arg("genome"), py::arg("seconds") = 10.0, py::arg("config") = py::none(),
        py::arg("coupling") = py::none(),
        "Integrate the genome's network open loop (all sensors 0) as `quadevo cpg` does. Returns t (s, every "
        "0.01 s), y (samples x neurons), theta (samples x 4 legs x joints, eq. 4's joint signals), neuron_names "
        "and joint_names.");
}

}  // namespace quadevo::python
