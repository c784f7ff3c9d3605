#include "genome/json.hpp"

#include <climits>
#include <cstdint>
#include <initializer_list>
#include <set>
#include <stdexcept>
#include <string_view>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/json_text.hpp"
#include "genome/names.hpp"
#include "genome/ops.hpp"

// Format: docs/formats.md, section "Genome".
namespace quadevo {

namespace {

constexpr const char* kFormat = "quadevo-genome";
constexpr int kVersion = 1;

using nlohmann::json;

std::string file_label(const std::string& file) { return file.empty() ? std::string("input") : file; }

std::string element(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

// Turns the JSON tree into a Genome, naming the path of the first defect.
class Reader : public JsonFieldReader {
 public:
  explicit Reader(const std::string& file) : JsonFieldReader(file_label(file)) {}

  const json& array_at(const json& obj, const std::string& path, const char* key, bool required) const {
    static const json kEmpty = json::array();
    const auto it = obj.find(key);
    if (it == obj.end()) {
      if (required) fail(child(path, key), "an array", "nothing (the key is missing)");
      return kEmpty;
    }
    if (!it->is_array()) fail(child(path, key), "an array", describe_json_value(*it));
    return *it;
  }

  std::string string_at(const json& obj, const std::string& path, const char* key, const std::string& expected) const {
    const json& v = require(obj, path, key, expected);
    if (!v.is_string()) fail(child(path, key), expected, describe_json_value(v));
    return v.get<std::string>();
  }

  int int_at(const json& obj, const std::string& path, const char* key) const {
    const json& v = require(obj, path, key, "an integer index");
    if (!v.is_number_integer()) fail(child(path, key), "an integer index", describe_json_value(v));
    if (v.is_number_unsigned()) {
      if (v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT_MAX))
        fail(child(path, key), "an integer index", describe_json_value(v));
    } else {
      const auto i = v.get<std::int64_t>();
      if (i < INT_MIN || i > INT_MAX) fail(child(path, key), "an integer index", describe_json_value(v));
    }
    return v.get<int>();
  }

  double double_at(const json& obj, const std::string& path, const char* key) const {
    const json& v = require(obj, path, key, "a number");
    if (!v.is_number()) fail(child(path, key), "a number", describe_json_value(v));
    return v.get<double>();
  }

  void check_header(const json& j) const {
    require_object(j, "");
    const std::string quoted = std::string("\"") + kFormat + "\"";
    const json& format = require(j, "", "format", quoted);
    if (!format.is_string() || format.get<std::string>() != kFormat) fail("format", quoted, describe_json_value(format));
    const json& version = require(j, "", "version", std::to_string(kVersion));
    if (!version.is_number_integer() || version.get<std::int64_t>() != kVersion)
      fail("version", std::to_string(kVersion) + " (the version this program reads)", describe_json_value(version));
  }

  json meta(const json& j) const {
    const auto it = j.find("meta");
    if (it == j.end()) return json();
    if (!it->is_object()) fail("meta", "an object", describe_json_value(*it));
    return *it;
  }

  MotorSynapse motor(const json& v, const std::string& path) const {
    object(v, path, {"leg", "joint", "neuron", "weight"});
    MotorSynapse s;
    const std::string leg_expected = "one of \"same\", \"lateral\", \"front_back\", \"diagonal\"";
    const std::string leg = string_at(v, path, "leg", leg_expected);
    const auto relation = parse_leg_relation(leg);
    if (!relation) fail(child(path, "leg"), leg_expected, describe_json_value(v["leg"]));
    s.leg = *relation;
    s.joint = int_at(v, path, "joint");
    s.neuron = int_at(v, path, "neuron");
    s.weight = double_at(v, path, "weight");
    return s;
  }

  SensorSynapse sensor(const json& v, const std::string& path) const {
    object(v, path, {"source", "weight"});
    SensorSynapse s;
    const std::string expected =
        "one of \"pitch\", \"roll\", \"own_foot\", \"lateral_foot\", \"front_back_foot\", \"diagonal_foot\"";
    const auto source = parse_sensor_source(string_at(v, path, "source", expected));
    if (!source) fail(child(path, "source"), expected, describe_json_value(v["source"]));
    s.source = *source;
    s.weight = double_at(v, path, "weight");
    return s;
  }

  NeuronNode neuron(const json& v, const std::string& path) const {
    object(v, path, {"op", "motor", "sensory"});
    NeuronNode n;
    const std::string op_expected = "one of \"+\", \"-\", \"0\"";
    const auto op = parse_op(string_at(v, path, "op", op_expected));
    if (!op) fail(child(path, "op"), op_expected, describe_json_value(v["op"]));
    n.op = *op;
    const json& motor = array_at(v, path, "motor", false);
    for (std::size_t i = 0; i < motor.size(); ++i) n.motor.push_back(this->motor(motor[i], element(child(path, "motor"), i)));
    const json& sensory = array_at(v, path, "sensory", false);
    for (std::size_t i = 0; i < sensory.size(); ++i)
      n.sensory.push_back(sensor(sensory[i], element(child(path, "sensory"), i)));
    return n;
  }

  Genome genome(const json& j) const {
    check_header(j);
    only_keys(j, "", {"format", "version", "joints", "meta"});
    Genome g;
    const json& joints = array_at(j, "", "joints", true);
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const std::string jpath = element("joints", i);
      require_object(joints[i], jpath);
      only_keys(joints[i], jpath, {"neurons"});
      JointNode joint;
      const json& neurons = array_at(joints[i], jpath, "neurons", true);
      for (std::size_t k = 0; k < neurons.size(); ++k)
        joint.neurons.push_back(neuron(neurons[k], element(child(jpath, "neurons"), k)));
      g.joints.push_back(std::move(joint));
    }
    return g;
  }

  void check_limits(const Genome& g, const GenomeLimits& limits) const {
    if (const auto problem = validate(g, limits)) throw InputError(file() + ": " + *problem);
  }
};

// The exact text nlohmann writes for `v` (shortest round-trip for doubles).
std::string number_text(double v) { return json(v).dump(); }

std::string quoted(const char* s) { return std::string("\"") + s + "\""; }

// Indent every line after the first by `pad`.
std::string indent_tail(const std::string& text, const std::string& pad) {
  std::string out;
  for (char c : text) {
    out += c;
    if (c == '\n') out += pad;
  }
  return out;
}

}  // namespace

json genome_to_json(const Genome& g, const json& meta) {
  if (!meta.is_null() && !meta.is_object()) throw std::invalid_argument("genome_to_json: meta must be an object");
  json joints = json::array();
  for (const auto& joint : g.joints) {
    json neurons = json::array();
    for (const auto& n : joint.neurons) {
      json motor = json::array();
      for (const auto& s : n.motor)
        motor.push_back(
            {{"leg", leg_relation_name(s.leg)}, {"joint", s.joint}, {"neuron", s.neuron}, {"weight", s.weight}});
      json sensory = json::array();
      for (const auto& s : n.sensory) sensory.push_back({{"source", sensor_source_name(s.source)}, {"weight", s.weight}});
      neurons.push_back({{"op", op_name(n.op)}, {"motor", std::move(motor)}, {"sensory", std::move(sensory)}});
    }
    joints.push_back({{"neurons", std::move(neurons)}});
  }
  json j = {{"format", kFormat}, {"version", kVersion}, {"joints", std::move(joints)}};
  if (!meta.is_null()) j["meta"] = meta;
  return j;
}

// Laid out by hand so that each synapse sits on one line and the header comes
// first; the numbers are nlohmann's, so genome_to_json and this agree.
std::string genome_to_text(const Genome& g, const json& meta) {
  if (!meta.is_null() && !meta.is_object()) throw std::invalid_argument("genome_to_text: meta must be an object");
  std::string out = "{\n  \"format\": " + quoted(kFormat) + ",\n  \"version\": " + std::to_string(kVersion) +
                    ",\n  \"joints\": [";
  for (std::size_t j = 0; j < g.joints.size(); ++j) {
    out += j ? ",\n" : "\n";
    out += "    {\n      \"neurons\": [";
    const auto& neurons = g.joints[j].neurons;
    for (std::size_t k = 0; k < neurons.size(); ++k) {
      const auto& n = neurons[k];
      out += k ? ",\n" : "\n";
      out += "        {\n          \"op\": " + quoted(op_name(n.op)) + ",\n          \"motor\": [";
      for (std::size_t m = 0; m < n.motor.size(); ++m) {
        const auto& s = n.motor[m];
        out += m ? ",\n" : "\n";
        out += "            {\"leg\": " + quoted(leg_relation_name(s.leg)) + ", \"joint\": " + std::to_string(s.joint) +
               ", \"neuron\": " + std::to_string(s.neuron) + ", \"weight\": " + number_text(s.weight) + "}";
      }
      out += n.motor.empty() ? "],\n" : "\n          ],\n";
      out += "          \"sensory\": [";
      for (std::size_t m = 0; m < n.sensory.size(); ++m) {
        const auto& s = n.sensory[m];
        out += m ? ",\n" : "\n";
        out += "            {\"source\": " + quoted(sensor_source_name(s.source)) +
               ", \"weight\": " + number_text(s.weight) + "}";
      }
      out += n.sensory.empty() ? "]\n" : "\n          ]\n";
      out += "        }";
    }
    out += neurons.empty() ? "]\n    }" : "\n      ]\n    }";
  }
  out += g.joints.empty() ? "]" : "\n  ]";
  if (!meta.is_null()) out += ",\n  \"meta\": " + indent_tail(meta.dump(2), "  ");
  out += "\n}\n";
  return out;
}

GenomeDocument genome_document_from_json(const json& j, const std::string& file, const GenomeLimits& limits) {
  const Reader reader(file);
  GenomeDocument doc;
  doc.genome = reader.genome(j);
  doc.meta = reader.meta(j);
  reader.check_limits(doc.genome, limits);
  return doc;
}

GenomeDocument genome_document_from_text(const std::string& text, const std::string& file,
                                         const GenomeLimits& limits) {
  return genome_document_from_json(parse_json_text(text, file_label(file)), file, limits);
}

GenomeDocument load_genome_document(const std::filesystem::path& path, const GenomeLimits& limits) {
  return genome_document_from_text(read_file(path), path.string(), limits);
}

Genome genome_from_json(const json& j, const std::string& file, const GenomeLimits& limits) {
  return genome_document_from_json(j, file, limits).genome;
}

Genome genome_from_text(const std::string& text, const std::string& file, const GenomeLimits& limits) {
  return genome_document_from_text(text, file, limits).genome;
}

Genome load_genome_file(const std::filesystem::path& path, const GenomeLimits& limits) {
  return load_genome_document(path, limits).genome;
}

json genome_meta_from_text(const std::string& text, const std::string& file) {
  const json j = parse_json_text(text, file_label(file));
  const Reader reader(file);
  reader.check_header(j);
  return reader.meta(j);
}

GenomeLimits file_limits() {
  GenomeLimits limits;
  limits.joints_min = 1;
  limits.joints_max = 4;
  limits.neurons_min = 1;
  limits.neurons_max = 4;
  limits.weight_min = 0.0;
  limits.weight_max = 4.0;
  limits.sensor_min = -1.0;
  limits.sensor_max = 1.0;
  return limits;
}

}  // namespace quadevo
