#include "config/controller_settings.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/json_text.hpp"

namespace quadevo {

namespace {

class JsonWriter {
 public:
  void real(const char* key, double& v, double, double, const char*) { out[key] = v; }
  void boolean(const char* key, bool& v, const char*) { out[key] = v; }
  template <class E, class Parse, class Name>
  void named(const char* key, E& v, Parse, Name name, const char*) {
    out[key] = name(v);
  }
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
};

class JsonReader {
 public:
  JsonReader(const nlohmann::json& j, const std::string& file, const std::string& where) : j_(j), file_(file), where_(where) {}

  void real(const char* key, double& out, double lo, double hi, const char*) {
    const nlohmann::json* n = find(key);
    if (!n) return;
    const std::string expected = "a number in [" + format_double(lo) + ", " + format_double(hi) + "]";
    if (!n->is_number()) fail(key, expected, describe_json_value(*n));
    const double x = n->get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) fail(key, expected, format_double(x));
    out = x;
  }
  void boolean(const char* key, bool& out, const char*) {
    const nlohmann::json* n = find(key);
    if (!n) return;
    if (!n->is_boolean()) fail(key, "true or false", describe_json_value(*n));
    out = n->get<bool>();
  }
  template <class E, class Parse, class Name>
  void named(const char* key, E& out, Parse parse, Name, const char*) {
    const nlohmann::json* n = find(key);
    if (!n) return;
    if (!n->is_string()) fail(key, "a string", describe_json_value(*n));
    out = parse(n->get<std::string>(), file_ + ": " + where_ + "." + key);
  }
  void finish() const {
    std::string known;
    for (const std::string& k : seen_) known += (known.empty() ? "" : ", ") + k;
    for (const auto& [key, unused] : j_.items()) {
      (void)unused;
      if (!seen_.count(key)) fail(key.c_str(), "a key of the controller's settings (" + known + "; docs/config.md)", "an unknown key");
    }
  }

 private:
  const nlohmann::json* find(const char* key) {
    seen_.insert(key);
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  [[noreturn]] void fail(const char* key, const std::string& expected, const std::string& got) const {
    throw_input_error(file_, where_ + "." + key, expected, got);
  }
  const nlohmann::json& j_;
  const std::string& file_;
  const std::string& where_;
  std::set<std::string> seen_;
};

}  // namespace

nlohmann::ordered_json controller_settings_json(const ControllerSettings& settings) {
  ControllerSettings copy = settings;
  JsonWriter w;
  visit_controller_settings(copy.estimator, copy.switching, w);
  return w.out;
}

ControllerSettings controller_settings_from_json(const nlohmann::json& j, const std::string& file, const std::string& where) {
  if (!j.is_object()) throw_input_error(file, where, "an object of the controller's settings ([adapt] keys)", describe_json_value(j));
  ControllerSettings s;
  JsonReader r(j, file, where);
  visit_controller_settings(s.estimator, s.switching, r);
  r.finish();
  validate_estimator_params(s.estimator, file + ": " + where);
  validate_switch_params(s.switching, file + ": " + where);
  return s;
}

}  // namespace quadevo
