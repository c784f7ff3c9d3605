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
  void retired(const char*, double, std::vector<std::string>&) {}  // not written: the key is gone
  template <class E, class Parse, class Name>
  void named(const char* key, E& v, Parse, Name name, const char*) {
    out[key] = name(v);
  }
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
};

// The shared JSON checks (core/json_text.hpp), with the field list's typed readers on top.
class JsonReader : public JsonFieldReader {
 public:
  JsonReader(const nlohmann::json& j, const std::string& file, const std::string& where)
      : JsonFieldReader(file), j_(j), where_(where) {}

  void real(const char* key, double& out, double lo, double hi, const char*) {
    const nlohmann::json* n = find(key);
    if (!n) return;
    const std::string expected = "a number in [" + format_double(lo) + ", " + format_double(hi) + "]";
    if (!n->is_number()) fail(child(where_, key), expected, describe_json_value(*n));
    const double x = n->get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) fail(child(where_, key), expected, format_double(x));
    out = x;
  }
  void boolean(const char* key, bool& out, const char*) {
    const nlohmann::json* n = find(key);
    if (!n) return;
    if (!n->is_boolean()) fail(child(where_, key), "true or false", describe_json_value(*n));
    out = n->get<bool>();
  }
  void retired(const char* key, double built_in, std::vector<std::string>& set_otherwise) {
    const nlohmann::json* n = find(key);
    retired_.insert(key);  // read, but not offered as a known key
    if (!n) return;
    if (!n->is_number()) fail(child(where_, key), "no such key (it was removed), or the number it had", describe_json_value(*n));
    const double x = n->get<double>();
    if (x != built_in) set_otherwise.push_back(std::string(key) + " = " + format_double(x));
  }
  template <class E, class Parse, class Name>
  void named(const char* key, E& out, Parse parse, Name, const char*) {
    const nlohmann::json* n = find(key);
    if (!n) return;
    if (!n->is_string()) fail(child(where_, key), "a string", describe_json_value(*n));
    out = parse(n->get<std::string>(), file() + ": " + child(where_, key));
  }
  // Unknown keys after the field list has been walked (only_keys needs a fixed list).
  void finish() const {
    std::string known;
    for (const std::string& k : seen_)
      if (!retired_.count(k)) known += (known.empty() ? "" : ", ") + k;
    for (const auto& [key, unused] : j_.items()) {
      (void)unused;
      if (!seen_.count(key)) fail(child(where_, key), "a key of the controller's settings (" + known + "; docs/config.md)", "an unknown key");
    }
  }

 private:
  const nlohmann::json* find(const char* key) {
    seen_.insert(key);
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  const nlohmann::json& j_;
  const std::string& where_;
  std::set<std::string> seen_;
  std::set<std::string> retired_;
};

}  // namespace

nlohmann::ordered_json controller_settings_json(const ControllerSettings& settings) {
  ControllerSettings copy = settings;
  JsonWriter w;
  visit_controller_settings(copy.estimator, copy.switching, w);
  return w.out;
}

ControllerSettings controller_settings_from_json(const nlohmann::json& j, const std::string& file, const std::string& where) {
  ControllerSettings s;
  JsonReader r(j, file, where);
  r.require_object(j, where);
  visit_controller_settings(s.estimator, s.switching, r);
  std::vector<std::string> removed_set;
  visit_removed_controller_keys(r, removed_set);
  r.finish();
  if (!removed_set.empty()) throw_removed_key(file, where + ".", removed_set.front());
  validate_estimator_params(s.estimator, file + ": " + where);
  validate_switch_params(s.switching, file + ": " + where);
  return s;
}

}  // namespace quadevo
