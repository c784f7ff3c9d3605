// quadevo.simulate: `quadevo simulate`'s episode (simulate/simulate.hpp), the
// same world flags and the same score object, and its trace as NumPy arrays.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "body/legs.hpp"
#include "simulate/simulate.hpp"

namespace quadevo::python {

namespace {

// Columns of the trace by name (eval/episode.hpp's TraceRecorder) as one array
// of shape (samples, names.size()), or (samples,) for one name.
py::array_t<double> columns(const Trace& trace, const std::vector<std::string>& names, bool squeeze) {
  std::vector<std::size_t> index;
  for (const std::string& name : names) {
    std::size_t i = 0;
    while (i < trace.columns.size() && trace.columns[i] != name) ++i;
    if (i == trace.columns.size()) throw std::logic_error("the trace has no column " + name);
    index.push_back(i);
  }
  const auto rows = static_cast<py::ssize_t>(trace.rows.size());
  const auto width = static_cast<py::ssize_t>(index.size());
  py::array_t<double> out = squeeze ? py::array_t<double>(rows) : py::array_t<double>({rows, width});
  double* data = out.mutable_data();
  for (py::ssize_t r = 0; r < rows; ++r)
    for (py::ssize_t c = 0; c < width; ++c)
      data[r * width + c] = trace.rows[static_cast<std::size_t>(r)][index[static_cast<std::size_t>(c)]];
  return out;
}

// The joints' columns "<leg>.<joint>.<what>" as (samples, 4 legs, 4 joints), rad.
py::array_t<double> joint_columns(const Trace& trace, const std::string& what) {
  std::vector<std::string> names;
  for (int leg = 0; leg < kLegs; ++leg)
    for (int j = 0; j < kJointsPerLeg; ++j) names.push_back(std::string(leg_name(leg)) + "." + phys_joint_name(j) + "." + what);
  py::array_t<double> flat = columns(trace, names, false);
  return flat.reshape({static_cast<py::ssize_t>(trace.rows.size()), static_cast<py::ssize_t>(kLegs),
                       static_cast<py::ssize_t>(kJointsPerLeg)});
}

py::dict trace_arrays(const Trace& trace) {
  std::vector<std::string> contacts, joints;
  for (int leg = 0; leg < kLegs; ++leg) contacts.push_back(std::string(leg_name(leg)) + ".contact");
  for (int j = 0; j < kJointsPerLeg; ++j) joints.emplace_back(phys_joint_name(j));
  py::dict out;
  out["time"] = columns(trace, {"t"}, true);
  out["pitch"] = columns(trace, {"pitch"}, true);
  out["roll"] = columns(trace, {"roll"}, true);
  out["contacts"] = columns(trace, contacts, false);
  out["joint_targets"] = joint_columns(trace, "target");
  out["joint_angles"] = joint_columns(trace, "angle");
  out["torso_position"] = columns(trace, {"x", "y", "z"}, false);
  out["joint_names"] = joints;
  // Every column, as `quadevo simulate --trace` writes them.
  out["columns"] = trace.columns;
  out["data"] = columns(trace, trace.columns, false);
  return out;
}

py::dict simulate(const py::object& genome, const py::object& config, const std::optional<std::string>& terrain,
                  const std::optional<std::string>& engine, const std::optional<double>& seconds, bool trace,
                  bool diagnose, const std::optional<std::uint64_t>& seed, const std::optional<std::string>& solver,
                  const std::optional<std::string>& coupling, const py::object& robot) {
  WorldFlags flags = world_flags_of(config);
  flags.terrain = terrain;
  flags.engine = engine;
  flags.seconds = seconds;
  flags.seed = seed;
  flags.solver = solver;
  flags.coupling = coupling;
  if (!robot.is_none()) flags.robot_file = path_text(robot);
  const ResolvedWorld resolved = resolve_world(flags, "simulate");
  const Genome g = genome_of(genome, resolved.limits);
  Trace recorded;
  SimulateRequest request;
  request.config_file = flags.config_file;
  request.diagnose = diagnose;
  request.trace = trace ? &recorded : nullptr;
  nlohmann::ordered_json score;
  {
    py::gil_scoped_release release;  // an episode is seconds of C++
    score = simulate_genome(resolved, g, request);
  }
  py::dict out = to_python(score);
  if (trace) out["trace"] = trace_arrays(recorded);
  return out;
}

}  // namespace

void bind_simulate(py::module_& m) {
  m.def("simulate", &simulate, py::arg("genome"), py::arg("config") = py::none(), py::arg("terrain") = py::none(),
        py::arg("engine") = py::none(), py::arg("seconds") = py::none(), py::arg("trace") = false,
        py::arg("diagnose") = false, py::arg("seed") = py::none(), py::arg("solver") = py::none(),
        py::arg("coupling") = py::none(), py::arg("robot") = py::none(),
        "One episode of `genome` (a Genome or a genome file), as `quadevo simulate GENOME` with --config "
        "(a Config or a config file), --terrain, --engine, --seconds, --seed, --solver, --coupling, --robot and "
        "--diagnose. Returns the CLI's JSON object as a dict; with trace=True also \"trace\": NumPy arrays of the "
        "episode's samples (time s, pitch and roll rad, contacts 0/1, joint_targets and joint_angles rad as "
        "[sample][leg][joint], torso_position m; and every column as `--trace` writes them).");
}

}  // namespace quadevo::python
