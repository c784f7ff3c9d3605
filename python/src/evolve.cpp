// quadevo.evolve and quadevo.resume: a run started or continued as `quadevo
// evolve --config|--preset ... --out DIR` and `quadevo evolve --resume DIR`
// do it (bp/run.hpp), on worker processes of this machine, so that the run
// directory is the CLI's byte for byte (less wall times). The GIL is released
// while the run goes; the progress callback takes it back for each generation.
#include <atomic>
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "adapt/entry_episode.hpp"
#include "bindings.hpp"
#include "bp/run.hpp"
#include "core/error.hpp"

namespace quadevo::python {

namespace {

py::dict report_dict(const GenerationReport& r) {
  py::dict d;
  d["generation"] = r.generation;
  d["generations"] = r.generations;
  d["budget"] = r.budget;
  d["evaluations"] = r.evaluations;
  d["total_evaluations"] = r.total_evaluations;
  d["simulated"] = r.simulated;
  d["total_simulated"] = r.total_simulated;
  d["best_fitness"] = r.best_fitness;
  d["mean_fitness"] = r.mean_fitness;
  d["worst_fitness"] = r.worst_fitness;
  d["best_joints"] = r.best_joints;
  d["best_neurons_per_joint"] = r.best_neurons_per_joint;
  d["best_total_neurons"] = r.best_total_neurons;
  d["best_distance"] = r.best_distance;
  d["best_tilt"] = r.best_tilt;
  d["best_fell"] = r.best_fell;
  d["wall_seconds"] = r.wall_seconds;
  d["progress"] = progress_text(r);
  return d;
}

// Runs `go` (start_run or resume_run) without the GIL. Each generation calls
// `progress` (if not None) with the GIL; an exception it raises, or Ctrl-C
// (a KeyboardInterrupt), stops the run after that generation, which is kept
// as a stop by SIGINT keeps it, and is raised here after the run returns.
template <class Go>
std::string run_from_python(RunOptions& options, const py::object& progress, Go go) {
  std::atomic<bool> stop{false};
  std::optional<py::error_already_set> raised;
  auto check = [&](const GenerationReport* report) {
    py::gil_scoped_acquire gil;
    if (raised) return;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (report && !progress.is_none()) progress(report_dict(*report));
    } catch (py::error_already_set& e) {
      raised.emplace(std::move(e));
      stop = true;
    }
  };
  options.stop = &stop;
  options.on_generation = [&](const GenerationReport& r) { check(&r); };
  options.on_batch = [&](int, std::int64_t, std::int64_t, double) { check(nullptr); };
  options.make_episode = [](const RunConfig& c) { return episode_factory(c, "config"); };
  RunOutcome outcome = RunOutcome::kFinished;
  {
    py::gil_scoped_release release;
    outcome = go(options);
  }
  if (raised) {
    raised->restore();
    throw py::error_already_set();
  }
  return outcome == RunOutcome::kFinished ? "finished" : "interrupted";
}

std::string evolve(const py::object& config, const py::object& out, const std::optional<int>& workers,
                   const py::object& progress) {
  // A Config (Config.preset(name) is --preset's configuration) or a config file, as --config.
  RunConfig c = py::isinstance<PyConfig>(config) ? config.cast<const PyConfig&>().config : load_config_file(path_text(config));
  if (workers) {
    if (*workers < 1 || *workers > 1024) throw_input_error("workers", "", "1..1024", std::to_string(*workers));
    c.workers = *workers;
  }
  RunOptions options;
  options.dir = path_text(out);
  return run_from_python(options, progress, [&c](const RunOptions& o) { return start_run(c, o); });
}

std::string resume(const py::object& dir, const std::optional<int>& workers, const py::object& progress) {
  if (workers && (*workers < 1 || *workers > 1024)) throw_input_error("workers", "", "1..1024", std::to_string(*workers));
  RunOptions options;
  options.dir = path_text(dir);
  const int count = workers.value_or(0);
  return run_from_python(options, progress, [count](const RunOptions& o) { return resume_run(o, count); });
}

}  // namespace

void bind_evolve(py::module_& m) {
  m.def("evolve", &evolve, py::arg("config"), py::arg("out"), py::arg("workers") = py::none(),
        py::arg("progress") = py::none(),
        "Start a run in `out` (new or empty) as `quadevo evolve --config FILE|--preset NAME --out DIR [--workers N]`: "
        "`config` is a Config (Config.preset(name) for --preset) or a config file. progress(report), if given, is called after "
        "every generation with its dict (generation, best_fitness, total_evaluations, wall_seconds, ...). "
        "Returns \"finished\", or \"interrupted\" when stopped (Ctrl-C, or an exception of progress, which is "
        "raised then); an interrupted run continues with resume(out).");
  m.def("resume", &resume, py::arg("dir"), py::arg("workers") = py::none(), py::arg("progress") = py::none(),
        "Continue the run in `dir` from its checkpoint, as `quadevo evolve --resume DIR [--workers N]`.");
}

}  // namespace quadevo::python
