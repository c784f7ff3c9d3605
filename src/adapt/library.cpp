#include "adapt/library.hpp"

#include <cmath>
#include <initializer_list>
#include <set>
#include <string_view>
#include <vector>

#include "config/run_config.hpp"
#include "core/error.hpp"
#include "rundir/run_directory.hpp"
#include "core/json_text.hpp"
#include "core/files.hpp"
#include "genome/json.hpp"

// Format: docs/formats.md, section "Controller library".
namespace quadevo {

namespace {

constexpr const char* kFormat = "quadevo-controller-library";
constexpr int kVersion = 1;

using nlohmann::json;
using ojson = nlohmann::ordered_json;

// Concatenation by appending (GCC 12 warns falsely on "..." + temporary).
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string s;
  for (std::string_view p : parts) s.append(p);
  return s;
}

// Duplicate keys and absurd nesting are errors, as in genome files.
json parse_json(const std::string& text, const std::string& file) { return parse_json_text(text, file); }

class Reader : public JsonFieldReader {
 public:
  Reader(std::string file, std::filesystem::path base) : JsonFieldReader(std::move(file)), base_(std::move(base)) {}

  double real(const json& obj, const std::string& path, const char* key, double lo, double hi) const {
    const json& v = require(obj, path, key, "a number");
    const std::string range = "a number in [" + format_double(lo) + ", " + format_double(hi) + "]";
    if (!v.is_number()) fail(child(path, key), range, describe_json_value(v));
    const double x = v.get<double>();
    if (!(std::isfinite(x) && x >= lo && x <= hi)) fail(child(path, key), range, describe_json_value(v));
    return x;
  }

  int integer(const json& obj, const std::string& path, const char* key, int lo, int hi) const {
    const json& v = require(obj, path, key, "an integer");
    const std::string range = "an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
    if (!v.is_number_integer()) fail(child(path, key), range, describe_json_value(v));
    const auto x = v.get<long long>();
    if (x < lo || x > hi) fail(child(path, key), range, describe_json_value(v));
    return static_cast<int>(x);
  }

  void cpg(const json& j, const std::string& path, LibraryEntry& e) const {
    object(j, path, {"tau", "tau_adapt", "b", "u0", "tau_f", "substeps", "coupling", "joint_gain", "hip_y_fallback_gain"});
    // The ranges of the run configuration (docs/config.md).
    e.cpg.tau = real(j, path, "tau", 1e-4, 100.0);
    e.cpg.tau_adapt = real(j, path, "tau_adapt", 1e-4, 100.0);
    e.cpg.b = real(j, path, "b", 0.0, 100.0);
    e.cpg.u0 = real(j, path, "u0", 0.0, 100.0);
    e.cpg.tau_f = real(j, path, "tau_f", 1e-3, 100.0);
    e.cpg.substeps = integer(j, path, "substeps", 1, 1000);
    // Optional: libraries written before the option have the paper's coupling.
    if (j.contains("coupling")) {
      const json& c = j.at("coupling");
      if (!c.is_string()) fail(child(path, "coupling"), "\"paper\" or \"inhibitory\"", describe_json_value(c));
      e.cpg.coupling = parse_coupling(c.get<std::string>(), file() + ": " + child(path, "coupling"));
    }
    e.joint_map.gain = real(j, path, "joint_gain", -10.0, 10.0);
    e.joint_map.hip_y_fallback_gain = real(j, path, "hip_y_fallback_gain", -10.0, 10.0);
  }

  LibraryEntry entry(const json& j, const std::string& path) const {
    object(j, path, {"label", "genome", "genome_file", "cpg", "source"});
    LibraryEntry e;
    const json& label = require(j, path, "label", "a string");
    if (!label.is_string()) fail(child(path, "label"), "a string", describe_json_value(label));
    e.label = label.get<std::string>();
    e.condition = parse_label(e.label, file() + ": " + child(path, "label"));
    const bool embedded = j.contains("genome"), named = j.contains("genome_file");
    if (embedded == named) {
      fail(path, "exactly one of the keys genome (embedded) or genome_file (a path)",
           embedded ? "both" : "neither");
    }
    if (embedded) {
      const GenomeDocument doc = genome_document_from_json(j.at("genome"), file() + ": " + child(path, "genome"),
                                                           library_limits());
      e.genome = doc.genome;
      e.genome_meta = doc.meta;
    } else {
      const json& f = j.at("genome_file");
      if (!f.is_string() || f.get<std::string>().empty()) {
        fail(child(path, "genome_file"), "a non-empty path string", describe_json_value(f));
      }
      e.genome_file = f.get<std::string>();
      std::filesystem::path p = e.genome_file;
      if (p.is_relative()) p = base_ / p;
      std::error_code ec;
      if (!std::filesystem::is_regular_file(p, ec)) {
        fail(child(path, "genome_file"), "an existing genome file", cat({"'", p.string(), "' (missing)"}));
      }
      const GenomeDocument doc = genome_document_from_text(
          read_file(p), file() + ": " + child(path, "genome_file") + ": " + p.string(), library_limits());
      e.genome = doc.genome;
      e.genome_meta = doc.meta;
    }
    if (j.contains("cpg")) cpg(j.at("cpg"), child(path, "cpg"), e);
    if (j.contains("source")) {
      if (!j.at("source").is_object()) fail(child(path, "source"), "an object", describe_json_value(j.at("source")));
      e.source = j.at("source");
    }
    return e;
  }

  ControllerLibrary library(const json& j) const {
    if (!j.is_object()) fail("", "an object", describe_json_value(j));
    only_keys(j, "", {"format", "version", "controller", "entries"});
    const std::string quoted_format = json(kFormat).dump();
    const json& format = require(j, "", "format", quoted_format);
    if (format != kFormat) fail("format", quoted_format, describe_json_value(format));
    const json& version = require(j, "", "version", "1");
    if (!version.is_number_integer() || version.get<long long>() != kVersion) fail("version", "1", describe_json_value(version));
    const json& entries = require(j, "", "entries", "an array of entries");
    if (!entries.is_array()) fail("entries", "an array of entries", describe_json_value(entries));
    ControllerLibrary lib;
    if (j.contains("controller")) lib.controller = controller_settings_from_json(j.at("controller"), file(), "controller");
    for (std::size_t i = 0; i < entries.size(); ++i) {
      std::string path = "entries[";
      path += std::to_string(i);
      path += "]";
      LibraryEntry e = entry(entries[i], path);
      if (lib.find(e.label) >= 0) {
        std::string got = "'";
        got += e.label;
        got += "' again";
        fail(child(path, "label"), "a label not used by an earlier entry", got);
      }
      lib.entries.push_back(std::move(e));
    }
    return lib;
  }

 private:
  std::filesystem::path base_;
};

ojson cpg_json(const LibraryEntry& e) {
  ojson c;
  c["tau"] = e.cpg.tau;
  c["tau_adapt"] = e.cpg.tau_adapt;
  c["b"] = e.cpg.b;
  c["u0"] = e.cpg.u0;
  c["tau_f"] = e.cpg.tau_f;
  c["substeps"] = e.cpg.substeps;
  c["coupling"] = to_string(e.cpg.coupling);
  c["joint_gain"] = e.joint_map.gain;
  c["hip_y_fallback_gain"] = e.joint_map.hip_y_fallback_gain;
  return c;
}

}  // namespace

const char* to_string(GroundClass c) {
  switch (c) {
    case GroundClass::kFlat: return "flat";
    case GroundClass::kRough: return "rough";
    case GroundClass::kSlope: return "slope";
  }
  return "?";
}

Condition condition_of(const TerrainSpec& t) {
  Condition c;
  if (t.slope_deg != 0.0) {
    c.cls = GroundClass::kSlope;
    c.slope_deg = t.slope_deg;
  } else if (t.rough) {
    c.cls = GroundClass::kRough;
  }
  return c;
}

Condition condition_of(const CourseSegment& s) { return condition_of(segment_terrain(s)); }

Condition parse_label(const std::string& label, const std::string& where) {
  if (label.rfind("course:", 0) == 0) throw_input_error(where, "", "a terrain spec without a course", "'" + label + "'");
  return condition_of(parse_terrain(label, where));
}

int ControllerLibrary::find(const std::string& label) const {
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (entries[i].label == label) return static_cast<int>(i);
  return -1;
}

GenomeLimits library_limits() {
  GenomeLimits l = file_limits();
  l.neurons_max = 8;
  l.weight_min = -100.0;
  l.weight_max = 100.0;
  l.sensor_min = -100.0;
  l.sensor_max = 100.0;
  return l;
}

ControllerLibrary library_from_text(const std::string& text, const std::string& file,
                                    const std::filesystem::path& base_dir) {
  const json j = parse_json(text, file);
  return Reader(file, base_dir).library(j);
}

ControllerLibrary load_library_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw_input_error(path.string(), "", "an existing controller library file", "nothing (no such file)");
  }
  return library_from_text(read_file(path), path.string(), path.parent_path());
}

std::string library_to_text(const ControllerLibrary& lib) {
  // Entries one after another; an embedded genome keeps the genome file's
  // own layout (one synapse per line), indented under its entry.
  std::string out = "{\n  \"format\": \"" + std::string(kFormat) + "\",\n  \"version\": " + std::to_string(kVersion) +
                    ",\n";
  if (lib.controller) out += "  \"controller\": " + controller_settings_json(*lib.controller).dump() + ",\n";
  out += "  \"entries\": [";
  for (std::size_t i = 0; i < lib.entries.size(); ++i) {
    const LibraryEntry& e = lib.entries[i];
    out += i ? ",\n    {\n" : "\n    {\n";
    out += "      \"label\": " + json(e.label).dump() + ",\n";
    out += "      \"cpg\": " + cpg_json(e).dump() + ",\n";
    if (!e.source.is_null()) out += "      \"source\": " + ojson(e.source).dump() + ",\n";
    if (!e.genome_file.empty()) {
      out += "      \"genome_file\": " + json(e.genome_file).dump() + "\n";
    } else {
      std::string g = genome_to_text(e.genome, e.genome_meta);
      while (!g.empty() && g.back() == '\n') g.pop_back();
      std::string indented;
      for (char c : g) {
        indented += c;
        if (c == '\n') indented += "      ";
      }
      out += "      \"genome\": " + indented + "\n";
    }
    out += "    }";
  }
  out += lib.entries.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

LibraryEntry entry_from_run(const std::filesystem::path& dir, const std::string& label) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw_input_error(dir.string(), "", "a run directory (quadevo evolve --out DIR)", "nothing (no such directory)");
  }
  const std::filesystem::path config_path = RunDirectory(dir).config();
  const std::filesystem::path best_path = RunDirectory(dir).best();
  if (!std::filesystem::is_regular_file(config_path, ec)) {
    throw_input_error(config_path.string(), "", "the run's configuration", "nothing (no such file)");
  }
  if (!std::filesystem::is_regular_file(best_path, ec)) {
    throw_input_error(best_path.string(), "", "the run's best genome (written after its first generation)",
                      "nothing (no such file)");
  }
  const RunConfig config = load_config_file(config_path.string());
  const GenomeDocument doc = load_genome_document(best_path, config.limits);
  LibraryEntry e;
  // A run evolved in the adaptive loop was scored as its adapt.entry.
  const bool in_loop = !config.adapt.library.empty();
  e.label = !label.empty() ? label : in_loop ? config.adapt.entry : config.terrain;
  e.condition = parse_label(e.label, !label.empty() ? "--label"
                                     : config_path.string() + (in_loop ? ": adapt.entry" : ": world.terrain"));
  e.genome = doc.genome;
  e.genome_meta = doc.meta;
  e.cpg = config.world.cpg;
  e.joint_map = config.world.joint_map;
  ojson src;
  // As given, so that a library committed beside its runs names them portably.
  std::filesystem::path run = dir.lexically_normal();
  if (!run.has_filename() && run.has_parent_path()) run = run.parent_path();  // "runs/x/" -> "runs/x"
  src["run"] = run.generic_string();
  src["terrain"] = config.terrain;
  src["seed"] = config.seed;
  src["solver"] = to_string(config.world.episode.solver);
  src["physics_substeps"] = config.world.episode.physics_substeps;
  e.source = json(src);
  return e;
}

}  // namespace quadevo
