// quadevo.Run and quadevo.Study: run and study directories read, never
// written, through the readers the report and `quadevo study summarize` use
// (report/run_data.hpp, rundir/run_directory.hpp, study/).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "bp/run.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "eval/result_json.hpp"
#include "report/run_data.hpp"
#include "study/study.hpp"
#include "study/summary.hpp"

namespace quadevo::python {

namespace {

namespace fs = std::filesystem;

template <class T>
py::object optional_value(const std::optional<T>& v) {
  return v ? py::cast(*v) : py::none();
}

py::dict generation_dict(const GenerationRow& r) {
  py::dict d;
  d["generation"] = r.generation;
  d["evaluations"] = r.evaluations;
  d["simulated"] = r.simulated;
  d["best"] = r.best;
  d["mean"] = r.mean;
  d["worst"] = r.worst;
  d["joints"] = r.joints;
  d["neurons_per_joint"] = r.neurons_per_joint;
  d["total_neurons"] = r.total_neurons;
  d["distance"] = r.distance;
  d["tilt"] = r.tilt;
  d["wall_seconds"] = r.wall_seconds;
  d["best_fell"] = optional_value(r.best_fell);
  return d;
}

// SummaryRow's fields under their own names (study/summary.hpp).
py::dict summary_dict(const SummaryRow& r) {
  py::dict d;
  d["group"] = r.group;
  d["run"] = r.run;
  d["seed"] = r.seed;
  d["status"] = r.status;
  d["generations_done"] = r.generations_done;
  d["terrain"] = r.terrain;
  d["coupling"] = r.coupling;
  d["engine"] = r.engine;
  d["individuals"] = r.individuals;
  d["generations"] = r.generations;
  d["episodes"] = r.episodes;
  d["simulated"] = r.simulated;
  d["wall_seconds"] = r.wall_seconds;
  d["best_fitness"] = r.best_fitness;
  d["joints"] = r.joints;
  d["neurons_per_joint"] = r.neurons_per_joint;
  d["total_neurons"] = r.total_neurons;
  d["distance"] = r.distance;
  d["tilt"] = r.tilt;
  d["fell"] = r.fell;
  d["cost_multiply_adds"] = r.cost_multiply_adds;
  d["cost_neurons"] = r.cost_neurons;
  d["period"] = optional_value(r.period);
  d["phase_p1_p3"] = optional_value(r.phase_p1_p3);
  d["phase_p2_p4"] = optional_value(r.phase_p2_p4);
  d["phase_p1_p2"] = optional_value(r.phase_p1_p2);
  d["open_loop_oscillates"] = r.open_loop_oscillates;
  d["open_loop_swing"] = r.open_loop_swing;
  d["ode_distance"] = optional_value(r.ode_distance);
  d["ode_fell"] = optional_value(r.ode_fell);
  d["algorithm"] = r.algorithm;
  d["budget"] = r.budget;
  d["episode_seconds"] = r.episode_seconds;
  d["episodes_to_walk"] = optional_value(r.episodes_to_walk);
  d["description"] = r.description;
  d["seed_from"] = r.seed_from;
  d["stride_hz"] = optional_value(r.stride_hz);
  d["duty_factor"] = optional_value(r.duty_factor);
  d["cost_of_transport"] = optional_value(r.cost_of_transport);
  d["slip_share"] = optional_value(r.slip_share);
  d["mujoco_distance"] = optional_value(r.mujoco_distance);
  d["mujoco_fell"] = optional_value(r.mujoco_fell);
  for (std::size_t k = 0; k < kBatteryCases.size(); ++k) {  // the summary.csv names of the transfer cases
    d[(std::string(kBatteryCases[k]) + "_distance").c_str()] = optional_value(r.battery_distance[k]);
    d[(std::string(kBatteryCases[k]) + "_fell").c_str()] = optional_value(r.battery_fell[k]);
  }
  d["pitch_return_slope"] = optional_value(r.pitch_return_slope);
  d["pool"] = r.pool;
  return d;
}

struct PyStudy {
  fs::path dir;       // empty for a study file read by Study.from_file
  std::string file;   // that file
  Study study;
};

// A summary.csv, one dict a row, as `quadevo study summarize` reads it back.
py::list summary_rows(const fs::path& file) {
  py::list rows;
  for (const SummaryRow& r : parse_summary_csv(read_file(file), file.string())) rows.append(summary_dict(r));
  return rows;
}

// Cells, runs and the summary are a study directory's.
const PyStudy& with_directory(const PyStudy& s) {
  if (s.dir.empty())
    throw_input_error(s.file, "", "a study directory (quadevo study FILE --out DIR makes one)", "a study file");
  return s;
}

// A run's phenotypes.bin (bp/run.hpp's read_phenotypes) as NumPy columns,
// one entry per simulated episode, in the order they were simulated.
py::dict phenotype_columns(const fs::path& dir) {
  const PhenotypeCache cache = read_phenotypes(dir);
  const auto n = static_cast<py::ssize_t>(cache.size());
  py::array_t<double> fitness(n), tilt(n), remaining(n), distance(n), sim_seconds(n);
  py::array_t<std::int32_t> samples(n);
  py::array_t<bool> fell(n), diverged(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const EpisodeResult& r = cache.entries()[static_cast<std::size_t>(i)].result;
    fitness.mutable_at(i) = r.fitness;
    tilt.mutable_at(i) = r.tilt;
    remaining.mutable_at(i) = r.remaining;
    distance.mutable_at(i) = r.distance;
    sim_seconds.mutable_at(i) = r.sim_seconds;
    samples.mutable_at(i) = r.samples;
    fell.mutable_at(i) = r.fell;
    diverged.mutable_at(i) = r.diverged;
  }
  py::dict d;
  d["fitness"] = fitness;
  d["tilt"] = tilt;
  d["remaining"] = remaining;
  d["distance"] = distance;
  d["sim_seconds"] = sim_seconds;
  d["samples"] = samples;
  d["fell"] = fell;
  d["diverged"] = diverged;
  return d;
}

}  // namespace

void bind_runs(py::module_& m) {
  py::class_<report::RunData>(m, "Run",
                              "A run directory (docs/formats.md), read as `quadevo report` reads it: whatever is "
                              "there, and what is missing in `missing`. Run(path) raises InputError when the "
                              "directory holds none of a run's files.")
      .def(py::init([](const py::object& path) { return report::load_run(path_text(path)); }), py::arg("path"))
      .def_property_readonly("dir", [](const report::RunData& r) { return r.dir.string(); })
      .def_property_readonly("config",
                             [](const report::RunData& r) -> py::object {
                               if (!r.has_config) return py::none();
                               PyConfig c;
                               c.config = r.config;
                               c.file = RunDirectory(r.dir).config().string();
                               return py::cast(c);
                             },
                             "Its config.toml as a Config, or None")
      .def_property_readonly("config_text", [](const report::RunData& r) { return r.config_text; })
      .def_property_readonly("best",
                             [](const report::RunData& r) -> py::object {
                               if (!r.best) return py::none();
                               PyGenome g;
                               g.document = *r.best;
                               g.source = (r.dir / r.best_source).string();
                               return py::cast(g);
                             },
                             "The best genome so far (best.json, else the latest history file), or None")
      .def_property_readonly("best_source", [](const report::RunData& r) { return r.best_source; })
      .def_property_readonly("best_result",
                             [](const report::RunData& r) -> py::object {
                               if (!r.best_result) return py::none();
                               return to_python(episode_result_json(*r.best_result));
                             },
                             "The best's score as evolve recorded it (the simulate keys), or None")
      .def_property_readonly("best_generation", [](const report::RunData& r) { return r.best_generation; })
      .def_property_readonly("generations",
                             [](const report::RunData& r) {
                               py::list rows;
                               for (const GenerationRow& g : r.generations) rows.append(generation_dict(g));
                               return rows;
                             },
                             "generations.csv, one dict per generation (fitness, m, deg, s)")
      .def_property_readonly("checkpoint_generation",
                             [](const report::RunData& r) -> py::object {
                               return r.has_checkpoint ? py::cast(r.checkpoint_generation) : py::none();
                             })
      .def_property_readonly("finished",
                             [](const report::RunData& r) { return fs::is_regular_file(RunDirectory(r.dir).finished()); },
                             "Its finished.json is there: the run ended (written once, then)")
      .def_property_readonly("total_evaluations", [](const report::RunData& r) { return r.total_evaluations; })
      .def_property_readonly("total_simulated", [](const report::RunData& r) { return r.total_simulated; })
      .def_property_readonly("wall_seconds", [](const report::RunData& r) { return r.wall_seconds; })
      .def_property_readonly("history_files", [](const report::RunData& r) { return r.history_files; })
      .def("phenotypes", [](const report::RunData& r) { return phenotype_columns(r.dir); },
           "Every episode the run simulated (its phenotypes.bin, docs/formats.md#phenotypesbin), in the order "
           "they were simulated, as NumPy columns: fitness, tilt, remaining, distance (m), sim_seconds (s), "
           "samples, fell, diverged. Raises InputError when the run has no cache (a committed run keeps none; "
           "quadevo.resume rebuilds it) or the cache of another world.")
      .def_property_readonly("missing", [](const report::RunData& r) { return r.missing; })
      .def_property_readonly("notes", [](const report::RunData& r) { return r.notes; })
      .def("__repr__", [](const report::RunData& r) { return "<quadevo.Run " + r.dir.string() + ">"; });

  py::class_<PyStudy>(m, "Study",
                      "A study directory (docs/study.md): its study file's groups and cells, its summary.csv, "
                      "its runs. Study(path) raises InputError when the directory holds no study.")
      .def(py::init([](const py::object& path) {
             PyStudy s;
             s.dir = path_text(path);
             s.study = load_study_directory(s.dir);
             return s;
           }),
           py::arg("path"))
      .def_static("from_file",
                  [](const py::object& path) {
                    PyStudy s;
                    s.file = path_text(path);
                    s.study = load_study_file(s.file);
                    return s;
                  },
                  py::arg("path"),
                  "A study file (e.g. studies/paper.toml) read and checked as `quadevo study FILE` reads it, every "
                  "cell's configuration built; its groups, no runs yet")
      .def_property_readonly("dir", [](const PyStudy& s) -> py::object {
        return s.dir.empty() ? py::none() : py::cast(s.dir.string());
      })
      .def_property_readonly("name", [](const PyStudy& s) { return s.study.name; })
      .def_property_readonly("description", [](const PyStudy& s) { return s.study.description; })
      .def_property_readonly("groups",
                             [](const PyStudy& s) {
                               py::list groups;
                               for (const StudyGroup& g : s.study.groups) {
                                 py::dict d;
                                 d["name"] = g.name;
                                 d["description"] = g.description;
                                 d["preset"] = g.preset;
                                 d["config"] = g.config_file;
                                 d["seeds"] = g.seeds;
                                 d["seed_from"] = g.seed_from;
                                 d["pool"] = g.pool;
                                 groups.append(d);
                               }
                               return groups;
                             })
      .def_property_readonly("cells",
                             [](const PyStudy& s) {
                               py::list cells;
                               for (const StudyCell& c : study_cells(s.study, with_directory(s).dir)) {
                                 const StudyGroup& g = s.study.groups[static_cast<std::size_t>(c.group)];
                                 py::dict d;
                                 d["name"] = c.name;
                                 d["group"] = g.name;
                                 d["seed"] = g.seeds[static_cast<std::size_t>(c.seed_index)];
                                 d["dir"] = c.dir.string();
                                 d["started"] = RunDirectory(c.dir).holds_any_run_file();
                                 cells.append(d);
                               }
                               return cells;
                             },
                             "Every cell in the order the study runs them (started: any of its run's files is there)")
      .def("runs",
           [](const PyStudy& s) {
             py::list runs;
             for (const StudyCell& c : study_cells(s.study, with_directory(s).dir))
               if (RunDirectory(c.dir).holds_any_run_file()) runs.append(py::cast(report::load_run(c.dir)));
             return runs;
           },
           "The started cells' runs, as Run")
      .def("status",
           [](const PyStudy& s) {
             const fs::path dir = with_directory(s).dir;
             return to_python(study_status_json(study_status(dir), dir.string()));
           },
           "Where the study stands, as `quadevo study status DIR --json` prints it: runs finished, unfinished and "
           "not started, each cell's last generation, and seconds_left (None while unknown)")
      .def("summary",
           [](const PyStudy& s) { return summary_rows(with_directory(s).dir / "summary.csv"); },
           "summary.csv (`quadevo study summarize`), one dict per run")
      .def("__repr__", [](const PyStudy& s) { return "<quadevo.Study " + (s.dir.empty() ? s.file : s.dir.string()) + ">"; });

  m.def("read_summary", [](const py::object& path) { return summary_rows(path_text(path)); }, py::arg("path"),
        "A summary.csv file by itself (`quadevo study summarize`'s, e.g. a copy beside a table), one dict per run "
        "as Study.summary() gives them; InputError names the file and the line");
}

}  // namespace quadevo::python
