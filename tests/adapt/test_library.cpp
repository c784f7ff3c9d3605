// The controller library file (adapt/library.hpp, docs/formats.md#controller-library).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/input_error.hpp"
#include "adapt/library.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "genome/json.hpp"

using namespace quadevo;
namespace fs = std::filesystem;

namespace {

// hip_x: a mutually inhibiting pair; knee: one neuron.
Genome small_genome() {
  Genome g;
  JointNode hip, knee;
  NeuronNode a, b, k;
  a.motor = {{LegRelation::kSame, 0, 1, 2.0}};
  b.motor = {{LegRelation::kSame, 0, 0, 2.0}};
  b.op = -1;
  k.motor = {{LegRelation::kSame, 0, 0, 1.5}};
  k.sensory = {{SensorSource::kPitch, 0.25}};
  hip.neurons = {a, b};
  knee.neurons = {k};
  g.joints = {hip, knee};
  return g;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("quadevo_adapt_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// The InputError message of loading `text` as a library in `dir`.
std::string error_of(const std::string& text, const fs::path& dir = fs::temp_directory_path()) {
  return ::quadevo::test::input_error_of([&] { library_from_text(text, "lib.json", dir); });
}

std::string with_entries(const std::string& entries) {
  return R"({"format": "quadevo-controller-library", "version": 1, "entries": [)" + entries + "]}";
}

std::string genome_json() { return genome_to_text(small_genome()); }

}  // namespace

TEST(Library, RoundTripsThroughText) {
  ControllerLibrary lib;
  for (const char* label : {"flat", "rough", "slope:14"}) {
    LibraryEntry e;
    e.label = label;
    e.condition = parse_label(label, "t");
    e.genome = small_genome();
    e.genome_meta = nlohmann::json{{"seed", 3}};
    e.cpg.tau = 0.07;
    e.joint_map.gain = 0.4;
    e.source = nlohmann::json{{"run", "/runs/x"}, {"terrain", label}};
    lib.entries.push_back(e);
  }
  const std::string text = library_to_text(lib);
  const ControllerLibrary back = library_from_text(text, "lib.json", ".");
  ASSERT_EQ(back.entries.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.entries[i].label, lib.entries[i].label);
    EXPECT_EQ(back.entries[i].genome, lib.entries[i].genome);
    EXPECT_EQ(back.entries[i].genome_meta, lib.entries[i].genome_meta);
    EXPECT_EQ(back.entries[i].source, lib.entries[i].source);
    EXPECT_DOUBLE_EQ(back.entries[i].cpg.tau, 0.07);
    EXPECT_DOUBLE_EQ(back.entries[i].joint_map.gain, 0.4);
  }
  EXPECT_EQ(back.entries[1].condition.cls, GroundClass::kRough);
  EXPECT_EQ(back.entries[2].condition.cls, GroundClass::kSlope);
  EXPECT_DOUBLE_EQ(back.entries[2].condition.slope_deg, 14.0);
  EXPECT_EQ(library_to_text(back), text);  // write -> read -> write: same bytes
  EXPECT_EQ(back.find("rough"), 1);
  EXPECT_EQ(back.find("slippery"), -1);
}

// The controller's settings a library may carry: any subset of the [adapt]
// controller keys, the rest the built-in defaults; they round-trip exactly,
// and a bad or unknown key names the file and controller.KEY.
TEST(Library, CarriesTheControllersSettings) {
  const std::string text = R"({"format": "quadevo-controller-library", "version": 1,
    "controller": {"incline_window_seconds": 0.2, "hold_steeper_slope": true, "handover": "fresh", "crest_hold_seconds": 3.6675344432896537},
    "entries": []})";
  const ControllerLibrary lib = library_from_text(text, "lib.json", ".");
  ASSERT_TRUE(lib.controller.has_value());
  EXPECT_EQ(lib.controller->estimator.incline_window_seconds, 0.2);
  EXPECT_EQ(lib.controller->estimator.rough_window_seconds, EstimatorParams{}.rough_window_seconds) << "the default";
  EXPECT_TRUE(lib.controller->switching.hold_steeper_slope);
  EXPECT_EQ(lib.controller->switching.handover, Handover::kFresh);
  const ControllerLibrary back = library_from_text(library_to_text(lib), "back.json", ".");
  ASSERT_TRUE(back.controller.has_value());
  EXPECT_EQ(controller_settings_json(*back.controller), controller_settings_json(*lib.controller));
  EXPECT_EQ(back.controller->switching.crest_hold_seconds, 3.6675344432896537);
  EXPECT_FALSE(library_from_text(with_entries(""), "lib.json", ".").controller.has_value());
  const auto bad = [](const std::string& controller) {
    return error_of(R"({"format": "quadevo-controller-library", "version": 1, "controller": )" + controller + R"(, "entries": []})");
  };
  EXPECT_NE(bad(R"({"blend": 1})").find("lib.json: controller.blend: expected a key of the controller's settings"), std::string::npos);
  EXPECT_NE(bad(R"({"blend_seconds": "long"})").find("lib.json: controller.blend_seconds: expected a number in [0, 10]"), std::string::npos);
  EXPECT_NE(bad(R"({"handover": "warm"})").find("controller.handover"), std::string::npos);
  EXPECT_NE(bad(R"({"crest_to_gentler_slope": true})").find("crest_to_gentler_slope: expected false without hold_steeper_slope"),
            std::string::npos) << "checked as the controller checks it";
  EXPECT_NE(bad("3").find("lib.json: controller: expected an object"), std::string::npos);
  // A removed key (docs/adaptive.md#removed-keys): at its built-in value it reads as absent, else it is refused.
  const ControllerLibrary removed = library_from_text(
      R"({"format": "quadevo-controller-library", "version": 1, "controller": {"switch_dwell_seconds": 0.0, "blend_seconds": 0.25},
          "entries": []})", "tune.json", ".");
  ASSERT_TRUE(removed.controller.has_value());
  EXPECT_EQ(removed.controller->switching.blend_seconds, 0.25);
  EXPECT_EQ(controller_settings_json(*removed.controller).count("switch_dwell_seconds"), 0u);
  EXPECT_NE(bad(R"({"switch_dwell_seconds": 0.1})").find("lib.json: controller.switch_dwell_seconds: expected no such key: it was removed"),
            std::string::npos);
  // Every removed key, as in a run config's [adapt] (the one list of them).
  const ControllerLibrary old_keys = library_from_text(
      R"({"format": "quadevo-controller-library", "version": 1, "controller": {"rough_floor_deg": 0, "default_baseline_deg": 0.7},
          "entries": []})", "old.json", ".");
  EXPECT_TRUE(old_keys.controller.has_value());
  EXPECT_NE(bad(R"({"default_baseline_deg": 0.5})").find("lib.json: controller.default_baseline_deg: expected no such key: it was removed"),
            std::string::npos);
  const std::string unknown = bad(R"({"no_such_key": 1})");  // the keys it offers are today's
  EXPECT_NE(unknown.find("controller.no_such_key: expected a key of the controller's settings (blend_seconds"), std::string::npos) << unknown;
  EXPECT_EQ(unknown.find("rough_floor_deg"), std::string::npos) << unknown;
  EXPECT_NE(bad(R"({"rough_floor_deg": "low"})").find("lib.json: controller.rough_floor_deg: expected no such key (it was removed), or the number it had"),
            std::string::npos);
}

TEST(Library, LabelsAreTerrainSpecsWithAClass) {
  EXPECT_EQ(parse_label("flat", "t").cls, GroundClass::kFlat);
  EXPECT_EQ(parse_label("friction=0.3", "t").cls, GroundClass::kFlat);  // friction is not sensed
  EXPECT_EQ(parse_label("rough:height=0.05", "t").cls, GroundClass::kRough);
  EXPECT_EQ(parse_label("rough+slope:5", "t").cls, GroundClass::kSlope);
  EXPECT_DOUBLE_EQ(parse_label("slope:-8", "t").slope_deg, -8.0);
  EXPECT_THROW(parse_label("hills", "t"), InputError);
  EXPECT_THROW(parse_label("course:flat(1m)", "t"), InputError);
}

TEST(Library, GenomeFileIsReadRelativeToTheLibrary) {
  const fs::path dir = scratch("genome_file");
  write(dir / "g.json", genome_json());
  const ControllerLibrary lib = library_from_text(with_entries(R"({"label": "flat", "genome_file": "g.json"})"), "lib.json", dir);
  ASSERT_EQ(lib.entries.size(), 1u);
  EXPECT_EQ(lib.entries[0].genome, small_genome());
  EXPECT_EQ(lib.entries[0].genome_file, "g.json");
  EXPECT_EQ(lib.entries[0].cpg.tau, CpgParams{}.tau);  // cpg is optional
}

TEST(Library, MalformedFilesNameTheFileAndField) {
  EXPECT_EQ(error_of("{"), error_of("{"));  // deterministic
  EXPECT_NE(error_of("{").find("lib.json: expected valid JSON, got "), std::string::npos) << error_of("{");
  EXPECT_EQ(error_of(R"({"format": "quadevo-genome", "version": 1, "entries": []})"),
            "lib.json: format: expected \"quadevo-controller-library\", got string \"quadevo-genome\"");
  EXPECT_EQ(error_of(R"({"format": "quadevo-controller-library", "version": 2, "entries": []})"),
            "lib.json: version: expected 1, got integer 2");
  EXPECT_EQ(error_of(R"({"format": "quadevo-controller-library", "version": 1})"),
            "lib.json: entries: expected an array of entries, got nothing (the key is missing)");
  EXPECT_EQ(error_of(R"({"format": "quadevo-controller-library", "version": 1, "entries": [], "x": 1})"),
            "lib.json: x: expected one of the keys format, version, controller, entries, got an unknown key");
  EXPECT_EQ(error_of(R"({"format": "quadevo-controller-library", "format": "x", "version": 1, "entries": []})"),
            "lib.json: format: expected each key once per object, got a repeated key");
  EXPECT_EQ(error_of(with_entries(R"({"genome_file": "g.json"})")),
            "lib.json: entries[0].label: expected a string, got nothing (the key is missing)");
  EXPECT_EQ(error_of(with_entries(R"({"label": "flat"})")),
            "lib.json: entries[0]: expected exactly one of the keys genome (embedded) or genome_file (a path), got neither");
  EXPECT_NE(error_of(with_entries(R"({"label": "hills", "genome_file": "g.json"})")).find("lib.json: entries[0].label"),
            std::string::npos);
  const std::string g = genome_json();
  EXPECT_EQ(error_of(with_entries(R"({"label": "flat", "genome": )" + g + "}," + R"({"label": "flat", "genome": )" + g + "}")),
            "lib.json: entries[1].label: expected a label not used by an earlier entry, got 'flat' again");
  EXPECT_EQ(error_of(with_entries(R"({"label": "flat", "genome": )" + g + R"(, "cpg": {"tau": -1}})")),
            "lib.json: entries[0].cpg.tau: expected a number in [1e-04, 100], got integer -1");
}

TEST(Library, MissingOrInvalidGenomeIsAnInputErrorNamingIt) {
  const fs::path dir = scratch("bad_genome");
  EXPECT_EQ(error_of(with_entries(R"({"label": "rough", "genome_file": "nope.json"})"), dir),
            "lib.json: entries[0].genome_file: expected an existing genome file, got '" + (dir / "nope.json").string() +
                "' (missing)");
  // An embedded genome with a dangling synapse source.
  std::string bad = genome_json();
  const std::size_t at = bad.find("\"neuron\": 1");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, 11, "\"neuron\": 5");
  EXPECT_EQ(error_of(with_entries(R"({"label": "flat", "genome": )" + bad + "}")),
            "lib.json: entries[0].genome: joints[0].neurons[0].motor[0].neuron: expected 0..1, got 5");
  // The same genome in a file.
  write(dir / "bad.json", bad);
  EXPECT_EQ(error_of(with_entries(R"({"label": "flat", "genome_file": "bad.json"})"), dir),
            "lib.json: entries[0].genome_file: " + (dir / "bad.json").string() +
                ": joints[0].neurons[0].motor[0].neuron: expected 0..1, got 5");
  EXPECT_THROW(load_library_file(dir / "no-library.json"), InputError);
}

TEST(Library, EntryFromRunNeedsARunDirectory) {
  const fs::path dir = scratch("not_a_run");
  try {
    entry_from_run(dir, "flat");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "config.toml").string() + ": expected the run's configuration, got nothing (no such file)");
  }
  EXPECT_THROW(entry_from_run(dir / "missing", "flat"), InputError);
}
