// quadevo.Config: a run configuration from a preset or a file, its keys read
// and set by their config names ("bp.individuals") with the config's own
// checks: a set goes through apply_config_overrides, a get reads the TOML
// that config_to_toml writes, so both walk the one field list.
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "core/error.hpp"
#include "core/files.hpp"

namespace quadevo::python {

namespace {

// What a set's errors name: not the file the config was read from, which the
// new value is not in.
constexpr const char* kSetSource = "quadevo.Config";

// "bp.individuals" -> ("bp", "individuals"); a top-level key has no section.
std::pair<std::string, std::string> split_key(const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return {"", key};
  return {key.substr(0, dot), key.substr(dot + 1)};
}

toml::table config_table(const RunConfig& c) {
  const std::string text = config_to_toml(c);
  toml::table t = toml::parse(text, std::string_view("quadevo.Config"));
  t.erase("robot");  // an embedded robot: the robot file's keys, not the config's
  return t;
}

py::object toml_to_python(const toml::node& n) {
  if (const auto* v = n.as_boolean()) return py::bool_(v->get());
  if (const auto* v = n.as_integer()) return py::int_(v->get());
  if (const auto* v = n.as_floating_point()) return py::float_(v->get());
  if (const auto* v = n.as_string()) return py::str(v->get());
  if (const auto* a = n.as_array()) {
    py::list out;
    for (const toml::node& e : *a) out.append(toml_to_python(e));
    return out;
  }
  throw std::logic_error("config_to_toml wrote a value of no known kind");
}

// A Python value as the TOML value a config file would hold.
void insert_value(toml::table& table, const std::string& key, const py::handle& value) {
  const auto [section, name] = split_key(key);
  toml::table* into = &table;
  if (!section.empty()) into = table.insert(section, toml::table{}).first->second.as_table();
  if (!into) throw_input_error(kSetSource, key, "a key inside a section", "\"" + section + "\" set as a key too");
  if (py::isinstance<py::bool_>(value)) {
    into->insert_or_assign(name, value.cast<bool>());
  } else if (py::isinstance<py::int_>(value)) {
    std::int64_t x = 0;
    try {
      x = value.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      throw_input_error(kSetSource, key, "an integer within 64 bits", py::str(value).cast<std::string>());
    }
    into->insert_or_assign(name, x);
  } else if (py::isinstance<py::float_>(value)) {
    into->insert_or_assign(name, value.cast<double>());
  } else if (py::isinstance<py::str>(value)) {
    into->insert_or_assign(name, value.cast<std::string>());
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    toml::array a;
    for (const py::handle& e : value) {
      if (!py::isinstance<py::str>(e))
        throw_input_error(kSetSource, key, "a list of strings", py::repr(value).cast<std::string>());
      a.push_back(e.cast<std::string>());
    }
    into->insert_or_assign(name, std::move(a));
  } else {
    throw_input_error(kSetSource, key, "a bool, int, float, str or list of str",
                      "a " + py::type::of(value).attr("__name__").cast<std::string>());
  }
}

std::vector<std::string> config_keys(const RunConfig& c) {
  std::vector<std::string> keys;
  for (const auto& [section, node] : config_table(c)) {
    if (const toml::table* t = node.as_table()) {
      for (const auto& [key, value] : *t) keys.push_back(std::string(section.str()) + "." + std::string(key.str()));
    } else {
      keys.push_back(std::string(section.str()));
    }
  }
  return keys;
}

py::object get_key(const PyConfig& self, const std::string& key) {
  const toml::table t = config_table(self.config);
  const auto [section, name] = split_key(key);
  const toml::node* n = section.empty() ? t.get(name) : nullptr;
  if (!section.empty())
    if (const toml::table* s = t.get_as<toml::table>(section)) n = s->get(name);
  if (!n || n->is_table()) throw py::key_error(key + " (quadevo.Config.keys() lists the keys, docs/config.md)");
  return toml_to_python(*n);
}

// Set keys at once, all or none: the checks see the whole change.
void set_keys(PyConfig& self, const py::dict& values) {
  toml::table overrides;
  for (const auto& [key, value] : values) insert_value(overrides, key.cast<std::string>(), value);
  RunConfig changed = self.config;
  apply_config_overrides(changed, overrides, kSetSource);
  self.config = std::move(changed);
}

}  // namespace

WorldFlags world_flags_of(const py::object& config) {
  WorldFlags flags;
  if (config.is_none()) return flags;
  if (py::isinstance<PyConfig>(config)) {
    const PyConfig& c = config.cast<const PyConfig&>();
    flags.config = c.config;
    flags.config_file = c.file;
    flags.preset = c.preset;
    return flags;
  }
  flags.config_file = path_text(config);
  return flags;
}

std::string path_text(const py::handle& path) {
  if (py::isinstance<py::str>(path)) return path.cast<std::string>();
  const py::object fspath = py::module_::import("os").attr("fspath");
  return fspath(path).cast<std::string>();
}

py::object to_python(const nlohmann::ordered_json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}
py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

void bind_config(py::module_& m) {
  py::class_<PyConfig>(m, "Config",
                       "A run configuration (docs/config.md). Config() is the built-in defaults (Table II on flat "
                       "ground); Config.preset(name) and Config.load(path) as `quadevo config`. Keys by their config "
                       "names: cfg[\"bp.individuals\"] = 20, with the config's own checks (InputError).")
      .def(py::init([] {
        PyConfig c;
        resolve_robot_and_terrain(c.config, "defaults");
        return c;
      }))
      .def_static("preset",
                  [](const std::string& name) {
                    PyConfig c;
                    c.config = preset_config(name);
                    c.preset = name;
                    return c;
                  },
                  py::arg("name"), "A built-in configuration: paper-flat, paper-rough, paper-slope-5, ..., quick")
      .def_static("load",
                  [](const py::object& path) {
                    PyConfig c;
                    c.file = path_text(path);
                    c.config = load_config_file(c.file);
                    return c;
                  },
                  py::arg("path"), "Read and check a config file (e.g. a run's config.toml)")
      .def_static("from_toml",
                  [](const std::string& text, const std::string& name) {
                    PyConfig c;
                    c.config = parse_config(text, name);
                    return c;
                  },
                  py::arg("text"), py::arg("name") = "<text>", "Parse config TOML; `name` is what its errors name")
      .def("__getitem__", &get_key, py::arg("key"))
      .def("__setitem__",
           [](PyConfig& self, const std::string& key, const py::object& value) {
             py::dict d;
             d[py::str(key)] = value;
             set_keys(self, d);
           },
           py::arg("key"), py::arg("value"))
      .def("update", &set_keys, py::arg("values"), "Set several keys at once, checked together (all or none)")
      .def("__contains__",
           [](const PyConfig& self, const std::string& key) {
             const std::vector<std::string> keys = config_keys(self.config);
             return std::find(keys.begin(), keys.end(), key) != keys.end();
           })
      .def("keys", [](const PyConfig& self) { return config_keys(self.config); }, "Every key, \"section.key\", in the file's order")
      .def("to_toml", [](const PyConfig& self) { return config_to_toml(self.config); },
           "The resolved configuration as `quadevo config` prints it")
      .def("save", [](const PyConfig& self, const py::object& path) { write_file_atomic(path_text(path), config_to_toml(self.config)); },
           py::arg("path"))
      .def("copy", [](const PyConfig& self) { return self; })
      .def_property_readonly("file", [](const PyConfig& self) { return self.file; }, "The file it was read from, or \"\"")
      .def_property_readonly("preset_name", [](const PyConfig& self) { return self.preset; }, "The preset it was made from, or \"\"")
      .def("__repr__", [](const PyConfig& self) {
        const std::string from = !self.file.empty() ? self.file : !self.preset.empty() ? "preset " + self.preset : "defaults";
        return "<quadevo.Config from " + from + ">";
      });
  m.def("presets", &preset_names, "The built-in configurations' names");
}

}  // namespace quadevo::python
