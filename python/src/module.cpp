// The extension module quadevo._quadevo; python/quadevo/__init__.py re-exports it.
#include <exception>
#include <string>

#include <pybind11/pybind11.h>

#include "core/error.hpp"
#include "core/output_error.hpp"
#include "core/version.hpp"
#include "bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_quadevo, m) {
  m.doc() = "quadevo: evolved CPG gaits for a simulated quadruped (docs/python.md)";
  m.attr("__version__") = quadevo::kVersion;
  // Bad input: the CLI's message, "<file>: <field>: expected ..., got ..."
  // (exit status 2 there). A file that cannot be written is an OSError (status 3).
  // A message may quote bytes of a file that are not UTF-8; they come through
  // as Python gives undecodable file names (surrogateescape), not as an empty message.
  static py::handle input_error = py::register_exception<quadevo::InputError>(m, "InputError", PyExc_ValueError);
  static py::handle output_error = py::register_exception<quadevo::OutputError>(m, "OutputError", PyExc_OSError);
  py::register_exception_translator([](std::exception_ptr p) {
    auto raise = [](py::handle type, const std::string& what) {
      PyObject* message = PyUnicode_DecodeUTF8(what.data(), static_cast<Py_ssize_t>(what.size()), "surrogateescape");
      PyErr_SetObject(type.ptr(), message);
      Py_XDECREF(message);
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const quadevo::InputError& e) {
      raise(input_error, e.what());
    } catch (const quadevo::OutputError& e) {
      raise(output_error, e.what());
    }
  });
  quadevo::python::bind_config(m);
  quadevo::python::bind_genome(m);
  quadevo::python::bind_simulate(m);
  quadevo::python::bind_runs(m);
  quadevo::python::bind_evolve(m);
}
