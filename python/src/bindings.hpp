#pragma once
// The C++ side of the Python package quadevo (docs/python.md): one file per
// part of the API, each a thin layer over the library the CLI calls, so that
// Python gets the CLI's checks, messages and numbers.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "config/run_config.hpp"
#include "config/world_flags.hpp"
#include "genome/json.hpp"

namespace quadevo::python {

namespace py = pybind11;

// quadevo.Config: a run configuration and where it came from.
struct PyConfig {
  RunConfig config;
  std::string file;    // the config file it was read from ("" for none)
  std::string preset;  // or the preset it was made from
};

// quadevo.Genome: a genome file's content and the name its messages use.
struct PyGenome {
  GenomeDocument document;
  std::string source;  // the file it was read from, or "<text>"
};

// The world flags of a `config` argument: None (the built-in defaults), a
// quadevo.Config, or the path of a config file (str or os.PathLike).
WorldFlags world_flags_of(const py::object& config);

// A `genome` argument, a quadevo.Genome or a genome file's path, read as the
// CLI reads its GENOME argument: checked against `limits` (a Genome again,
// through its exact JSON, so that its errors are the file's).
Genome genome_of(const py::object& genome, const GenomeLimits& limits);

// A path argument (str or os.PathLike) as text.
std::string path_text(const py::handle& path);

// JSON as Python objects, through Python's json.loads of the CLI's own text:
// the same numbers, keys in the same order.
py::object to_python(const nlohmann::ordered_json& j);
py::object to_python(const nlohmann::json& j);

void bind_genome(py::module_& m);
void bind_config(py::module_& m);
void bind_simulate(py::module_& m);
void bind_runs(py::module_& m);
void bind_evolve(py::module_& m);

}  // namespace quadevo::python
