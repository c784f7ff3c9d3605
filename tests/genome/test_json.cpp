// Genome JSON: bit-exact round trips, meta, and every rejection naming its path
// (src/genome/json.cpp, format in docs/formats.md).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/error.hpp"
#include "genome/json.hpp"
#include "genome/ops.hpp"
#include "genome_test_util.hpp"

namespace quadevo {
namespace {

using nlohmann::json;

// A random double in [lo, hi] drawn from random bit patterns, so that every
// exponent (subnormals included) is exercised, not only uniform-looking values.
double random_bits_in(Rng& rng, double lo, double hi) {
  for (;;) {
    const double v = std::bit_cast<double>(rng.next());
    if (std::isfinite(v) && v >= lo && v <= hi) return v;
  }
}

TEST(GenomeJson, RoundTripsRandomGenomesBitExactly) {
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    Rng rng = Rng::stream(seed, {77});
    const Genome g = random_genome(rng, file_limits());
    const Genome from_text = genome_from_text(genome_to_text(g), "t.json", file_limits());
    const Genome from_json = genome_from_json(genome_to_json(g), "t.json", file_limits());
    ASSERT_TRUE(test::bit_identical(g, from_text)) << "seed " << seed;
    ASSERT_TRUE(test::bit_identical(g, from_json)) << "seed " << seed;
  }
}

TEST(GenomeJson, RoundTripsArbitraryDoublesBitExactly) {
  Rng rng(2024);
  for (int trial = 0; trial < 200; ++trial) {
    GenomeLimits dense = file_limits();
    dense.motor_density = 1.0;
    dense.sensor_density = 1.0;
    Genome g = random_genome(rng, dense);
    for (auto& j : g.joints)
      for (auto& n : j.neurons) {
        for (auto& s : n.motor) s.weight = random_bits_in(rng, 0.0, 4.0);
        for (auto& s : n.sensory) s.weight = random_bits_in(rng, -1.0, 1.0);
      }
    // Edge values: the bounds, the smallest subnormal, -0.0, and neighbours of 1/3.
    auto& first = g.joints[0].neurons[0];
    first.motor[0].weight = 4.0;
    first.sensory[0].weight = -0.0;
    first.sensory[1].weight = std::numeric_limits<double>::denorm_min();
    first.sensory[2].weight = std::nextafter(1.0 / 3.0, 1.0);
    first.sensory[3].weight = -1.0;
    first.sensory[4].weight = std::nextafter(1.0, 0.0);
    const std::string text = genome_to_text(g);
    const Genome back = genome_from_text(text, "t.json", file_limits());
    ASSERT_TRUE(test::bit_identical(g, back)) << text;
    // Writing again gives the same bytes.
    ASSERT_EQ(genome_to_text(back), text);
  }
}

TEST(GenomeJson, TextAndJsonAgree) {
  Rng rng(5);
  const json meta = {{"fitness", 0.125}, {"seed", 18446744073709551615ULL}};
  for (int t = 0; t < 20; ++t) {
    const Genome g = random_genome(rng, file_limits());
    EXPECT_EQ(json::parse(genome_to_text(g, meta)), genome_to_json(g, meta));
    EXPECT_EQ(json::parse(genome_to_text(g)), genome_to_json(g));
  }
}

TEST(GenomeJson, WritesTheDocumentedShape) {
  Genome g = test::genome_with_ops({{1, -1}, {0}});
  g.joints[0].neurons[0].motor.push_back({LegRelation::kFrontBack, 0, 1, 2.5});
  g.joints[0].neurons[1].sensory.push_back({SensorSource::kDiagonalFoot, -0.3});
  const json j = genome_to_json(g);
  EXPECT_EQ(j["format"], "quadevo-genome");
  EXPECT_EQ(j["version"], 1);
  EXPECT_FALSE(j.contains("meta"));
  EXPECT_EQ(j["joints"][0]["neurons"][0]["op"], "+");
  EXPECT_EQ(j["joints"][0]["neurons"][1]["op"], "-");
  EXPECT_EQ(j["joints"][1]["neurons"][0]["op"], "0");
  EXPECT_EQ(j["joints"][0]["neurons"][0]["motor"][0],
            (json{{"leg", "front_back"}, {"joint", 0}, {"neuron", 1}, {"weight", 2.5}}));
  EXPECT_EQ(j["joints"][0]["neurons"][1]["sensory"][0], (json{{"source", "diagonal_foot"}, {"weight", -0.3}}));
  const std::string text = genome_to_text(g);
  EXPECT_EQ(text.rfind("{\n  \"format\": \"quadevo-genome\",\n  \"version\": 1,", 0), 0u) << text;
  EXPECT_NE(text.find("{\"leg\": \"front_back\", \"joint\": 0, \"neuron\": 1, \"weight\": 2.5}"), std::string::npos);
}

TEST(GenomeJson, MetaIsCarriedUntouched) {
  Rng rng(8);
  const Genome g = random_genome(rng, file_limits());
  const json meta = {{"fitness", 1.0 / 3.0},
                     {"seed", 18446744073709551615ULL},
                     {"nested", {{"list", {1, "two", nullptr, false}}, {"empty", json::object()}}}};
  const std::string text = genome_to_text(g, meta);
  const GenomeDocument doc = genome_document_from_text(text, "m.json", file_limits());
  EXPECT_EQ(doc.meta, meta);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(doc.meta["fitness"].get<double>()), std::bit_cast<std::uint64_t>(1.0 / 3.0));
  EXPECT_EQ(genome_meta_from_text(text, "m.json"), meta);
  EXPECT_TRUE(genome_meta_from_text(genome_to_text(g), "m.json").is_null());
  EXPECT_TRUE(genome_document_from_text(genome_to_text(g), "m.json", file_limits()).meta.is_null());
  EXPECT_THROW(genome_to_json(g, json::array()), std::invalid_argument);
}

TEST(GenomeJson, GenomeIsCheckedAgainstTheGivenLimits) {
  Rng rng(9);
  const std::string four = genome_to_text(random_genome(rng, file_limits(), 4));
  EXPECT_NO_THROW(genome_from_text(four, "g.json", file_limits()));
  try {
    genome_from_text(four, "g.json", GenomeLimits{});
    FAIL() << "4 joints accepted under joints_max = 3";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "g.json: joints: expected 1..3 joints, got 4");
  }
}

TEST(GenomeJson, FileLimitsAreTheStructuralMaxima) {
  const GenomeLimits l = file_limits();
  EXPECT_EQ(l.joints_min, 1);
  EXPECT_EQ(l.joints_max, 4);
  EXPECT_EQ(l.neurons_min, 1);
  EXPECT_EQ(l.neurons_max, 4);
  EXPECT_EQ(l.weight_min, 0.0);
  EXPECT_EQ(l.weight_max, 4.0);
  EXPECT_EQ(l.sensor_min, -1.0);
  EXPECT_EQ(l.sensor_max, 1.0);
}

TEST(GenomeJson, LoadsFilesAndNamesMissingOnes) {
  const auto dir = std::filesystem::temp_directory_path() / ("quadevo_test_genome_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "g.json";
  Rng rng(10);
  const Genome g = random_genome(rng, file_limits());
  {
    std::ofstream out(path);
    out << genome_to_text(g, {{"note", "x"}});
  }
  EXPECT_TRUE(test::bit_identical(load_genome_file(path, file_limits()), g));
  EXPECT_EQ(load_genome_document(path, file_limits()).meta, (json{{"note", "x"}}));
  try {
    load_genome_file(dir / "absent.json", file_limits());
    FAIL() << "no error for a missing file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.json"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// The text that each rejection case starts from: 2 joints of 2 neurons.
json base_document() {
  Genome g = test::genome_with_ops({{1, -1}, {1, -1}});
  test::add_mutual_inhibition(g, 2.0);
  g.joints[1].neurons[0].motor.push_back({LegRelation::kLateral, 0, 0, 1.0});
  g.joints[1].neurons[0].sensory.push_back({SensorSource::kOwnFoot, 0.5});
  return genome_to_json(g, {{"fitness", 1.5}});
}

struct RejectCase {
  const char* name;
  std::function<std::string()> text;
  const char* message;  // the whole message after "bad.json: ", or its start when ending in "..."
};

std::string edited(const std::function<void(json&)>& edit) {
  json j = base_document();
  edit(j);
  return j.dump(2);
}

json& neuron(json& j, int joint, int k) { return j["joints"][joint]["neurons"][k]; }

void expect_rejected(const RejectCase& c) {
  try {
    genome_from_text(c.text(), "bad.json", file_limits());
    ADD_FAILURE() << c.name << ": accepted";
  } catch (const InputError& e) {
    std::string expected = std::string("bad.json: ") + c.message;
    std::string got = e.what();
    if (expected.size() > 3 && expected.ends_with("...")) {
      expected.resize(expected.size() - 3);
      got = got.substr(0, expected.size());
    }
    EXPECT_EQ(got, expected) << c.name << ": full message: " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << c.name << ": not an InputError: " << e.what();
  }
}

TEST(GenomeJson, BaseDocumentIsAccepted) {
  EXPECT_NO_THROW(genome_from_text(base_document().dump(), "bad.json", file_limits()));
}

TEST(GenomeJson, RejectsEveryDefectWithItsPath) {
  const std::string base = base_document().dump(2);
  const std::vector<RejectCase> cases = {
      // Syntax.
      {"truncated", [&] { return base.substr(0, base.size() / 2); }, "expected valid JSON, got parse error at line ..."},
      {"empty", [] { return std::string(); }, "expected valid JSON, got parse error at line 1, column 1: ..."},
      {"trailing garbage", [&] { return base + "x"; }, "expected valid JSON, got parse error ..."},
      {"number overflow", [&] { return std::string(R"({"format": "quadevo-genome", "version": 1e999})"); },
       "expected valid JSON, got number overflow parsing '1e999'"},
      {"repeated key",
       [] {
         return std::string(
             R"({"format": "quadevo-genome", "version": 1, "joints": [{"neurons": [{"op": "+", "motor": [],)"
             R"( "sensory": [{"source": "pitch", "weight": 0.5, "weight": 0.7}]}]}]})");
       },
       "joints[0].neurons[0].sensory[0].weight: expected each key once per object, got a repeated key"},
      // Header.
      {"root array", [] { return std::string("[1, 2]"); }, "(root): expected an object, got an array"},
      {"wrong format", [] { return edited([](json& j) { j["format"] = "quadevo-config"; }); },
       "format: expected \"quadevo-genome\", got string \"quadevo-config\""},
      {"missing format", [] { return edited([](json& j) { j.erase("format"); }); },
       "format: expected \"quadevo-genome\", got nothing (the key is missing)"},
      {"version 2", [] { return edited([](json& j) { j["version"] = 2; }); },
       "version: expected 1 (the version this program reads), got integer 2"},
      {"version string", [] { return edited([](json& j) { j["version"] = "1"; }); },
       "version: expected 1 (the version this program reads), got string \"1\""},
      {"unknown root key", [] { return edited([](json& j) { j["joint"] = 1; }); },
       "joint: expected one of the keys format, version, joints, meta, got an unknown key"},
      {"meta not an object", [] { return edited([](json& j) { j["meta"] = 3; }); },
       "meta: expected an object, got integer 3"},
      // Structure and types.
      {"missing joints", [] { return edited([](json& j) { j.erase("joints"); }); },
       "joints: expected an array, got nothing (the key is missing)"},
      {"joints object", [] { return edited([](json& j) { j["joints"] = json::object(); }); },
       "joints: expected an array, got an object"},
      {"joint not object", [] { return edited([](json& j) { j["joints"][1] = 7; }); },
       "joints[1]: expected an object, got integer 7"},
      {"unknown joint key", [] { return edited([](json& j) { j["joints"][0]["ops"] = "+"; }); },
       "joints[0].ops: expected one of the keys neurons, got an unknown key"},
      {"missing neurons", [] { return edited([](json& j) { j["joints"][1].erase("neurons"); }); },
       "joints[1].neurons: expected an array, got nothing (the key is missing)"},
      {"neuron not object", [] { return edited([](json& j) { neuron(j, 0, 1) = "n"; }); },
       "joints[0].neurons[1]: expected an object, got string \"n\""},
      {"unknown neuron key", [] { return edited([](json& j) { neuron(j, 0, 1)["weights"] = json::array(); }); },
       "joints[0].neurons[1].weights: expected one of the keys op, motor, sensory, got an unknown key"},
      {"missing op", [] { return edited([](json& j) { neuron(j, 1, 0).erase("op"); }); },
       "joints[1].neurons[0].op: expected one of \"+\", \"-\", \"0\", got nothing (the key is missing)"},
      {"op number", [] { return edited([](json& j) { neuron(j, 1, 0)["op"] = 1; }); },
       "joints[1].neurons[0].op: expected one of \"+\", \"-\", \"0\", got integer 1"},
      {"op text", [] { return edited([](json& j) { neuron(j, 1, 0)["op"] = "plus"; }); },
       "joints[1].neurons[0].op: expected one of \"+\", \"-\", \"0\", got string \"plus\""},
      {"motor object", [] { return edited([](json& j) { neuron(j, 1, 0)["motor"] = json::object(); }); },
       "joints[1].neurons[0].motor: expected an array, got an object"},
      {"synapse not object", [] { return edited([](json& j) { neuron(j, 1, 0)["motor"][1] = 2.5; }); },
       "joints[1].neurons[0].motor[1]: expected an object, got number 2.5"},
      {"unknown synapse key", [] { return edited([](json& j) { neuron(j, 1, 0)["motor"][1]["gain"] = 1; }); },
       "joints[1].neurons[0].motor[1].gain: expected one of the keys leg, joint, neuron, weight, got an unknown key"},
      {"leg name", [] { return edited([](json& j) { neuron(j, 1, 0)["motor"][1]["leg"] = "left"; }); },
       "joints[1].neurons[0].motor[1].leg: expected one of \"same\", \"lateral\", \"front_back\", \"diagonal\", got "
       "string \"left\""},
      {"joint float", [] { return edited([](json& j) { neuron(j, 1, 0)["motor"][1]["joint"] = 0.5; }); },
       "joints[1].neurons[0].motor[1].joint: expected an integer index, got number 0.5"},
      {"neuron string", [] { return edited([](json& j) { neuron(j, 1, 0)["motor"][1]["neuron"] = "0"; }); },
       "joints[1].neurons[0].motor[1].neuron: expected an integer index, got string \"0\""},
      {"joint huge", [] { return edited([](json& j) { neuron(j, 1, 0)["motor"][1]["joint"] = 1ULL << 40; }); },
       "joints[1].neurons[0].motor[1].joint: expected an integer index, got integer 1099511627776"},
      {"missing weight", [] { return edited([](json& j) { neuron(j, 1, 0)["motor"][1].erase("weight"); }); },
       "joints[1].neurons[0].motor[1].weight: expected a number, got nothing (the key is missing)"},
      {"weight string", [] { return edited([](json& j) { neuron(j, 1, 0)["motor"][1]["weight"] = "1"; }); },
       "joints[1].neurons[0].motor[1].weight: expected a number, got string \"1\""},
      {"weight null", [] { return edited([](json& j) { neuron(j, 1, 0)["motor"][1]["weight"] = nullptr; }); },
       "joints[1].neurons[0].motor[1].weight: expected a number, got null"},
      {"sensor source", [] { return edited([](json& j) { neuron(j, 1, 0)["sensory"][0]["source"] = "yaw"; }); },
       "joints[1].neurons[0].sensory[0].source: expected one of \"pitch\", \"roll\", \"own_foot\", \"lateral_foot\", "
       "\"front_back_foot\", \"diagonal_foot\", got string \"yaw\""},
      {"unknown sensor key", [] { return edited([](json& j) { neuron(j, 1, 0)["sensory"][0]["leg"] = "same"; }); },
       "joints[1].neurons[0].sensory[0].leg: expected one of the keys source, weight, got an unknown key"},
      // Ranges and references (validate()).
      {"no joints", [] { return edited([](json& j) { j["joints"] = json::array(); }); },
       "joints: expected 1..4 joints, got 0"},
      {"too many joints",
       [] {
         return edited([](json& j) {
           for (int i = 0; i < 3; ++i) j["joints"].push_back(j["joints"][0]);
         });
       },
       "joints: expected 1..4 joints, got 5"},
      {"no neurons", [] { return edited([](json& j) { j["joints"][0]["neurons"] = json::array(); }); },
       "joints[0].neurons: expected 1..4 neurons, got 0"},
      {"too many neurons",
       [] {
         return edited([](json& j) {
           for (int i = 0; i < 3; ++i) j["joints"][0]["neurons"].push_back(neuron(j, 0, 0));
         });
       },
       "joints[0].neurons: expected 1..4 neurons, got 5"},
      {"weight above", [] { return edited([](json& j) { neuron(j, 0, 1)["motor"][0]["weight"] = 4.25; }); },
       "joints[0].neurons[1].motor[0].weight: expected a finite value in [0, 4], got 4.25"},
      {"weight below", [] { return edited([](json& j) { neuron(j, 0, 1)["motor"][0]["weight"] = -1; }); },
       "joints[0].neurons[1].motor[0].weight: expected a finite value in [0, 4], got -1"},
      {"sensor weight", [] { return edited([](json& j) { neuron(j, 1, 0)["sensory"][0]["weight"] = 1.5; }); },
       "joints[1].neurons[0].sensory[0].weight: expected a finite value in [-1, 1], got 1.5"},
      {"dangling joint", [] { return edited([](json& j) { neuron(j, 1, 0)["motor"][1]["joint"] = 2; }); },
       "joints[1].neurons[0].motor[1].joint: expected 0..1, got 2"},
      {"dangling neuron", [] { return edited([](json& j) { neuron(j, 1, 0)["motor"][1]["neuron"] = 3; }); },
       "joints[1].neurons[0].motor[1].neuron: expected 0..1, got 3"},
      {"negative neuron", [] { return edited([](json& j) { neuron(j, 1, 0)["motor"][1]["neuron"] = -1; }); },
       "joints[1].neurons[0].motor[1].neuron: expected 0..1, got -1"},
      {"self synapse", [] { return edited([](json& j) { neuron(j, 0, 0)["motor"][0]["neuron"] = 0; }); },
       "joints[0].neurons[0].motor[0]: expected a source other than the neuron itself, got a self-synapse (same leg, "
       "joint 0, neuron 0)"},
      {"duplicate motor",
       [] { return edited([](json& j) { neuron(j, 1, 0)["motor"].push_back(neuron(j, 1, 0)["motor"][1]); }); },
       "joints[1].neurons[0].motor[2]: expected a source not used by another motor synapse of this neuron, got the "
       "source of motor[1] (lateral, joint 0, neuron 0)"},
      {"duplicate sensor",
       [] { return edited([](json& j) { neuron(j, 1, 0)["sensory"].push_back(neuron(j, 1, 0)["sensory"][0]); }); },
       "joints[1].neurons[0].sensory[1].source: expected a source not used by another sensory synapse of this "
       "neuron, got the source of sensory[0]"},
  };
  for (const auto& c : cases) expect_rejected(c);
}

TEST(GenomeJson, MotorAndSensoryMayBeOmitted) {
  const std::string text =
      R"({"format": "quadevo-genome", "version": 1, "joints": [{"neurons": [{"op": "+"}, {"op": "-"}]}]})";
  const Genome g = genome_from_text(text, "short.json", file_limits());
  EXPECT_EQ(g, test::genome_with_ops({{1, -1}}));
}

TEST(GenomeJson, MetaReaderChecksHeaderButNotTheGenome) {
  EXPECT_EQ(genome_meta_from_text(R"({"format": "quadevo-genome", "version": 1, "meta": {"a": 1}})", "x.json"),
            (json{{"a", 1}}));
  EXPECT_THROW(genome_meta_from_text(R"({"format": "other", "version": 1})", "x.json"), InputError);
  EXPECT_THROW(genome_meta_from_text("{", "x.json"), InputError);
  EXPECT_THROW(genome_meta_from_text(R"({"format": "quadevo-genome", "version": 1, "meta": []})", "x.json"),
               InputError);
}

}  // namespace
}  // namespace quadevo
