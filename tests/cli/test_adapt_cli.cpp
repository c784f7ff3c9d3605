// quadevo library add|show and quadevo adapt, run as a user would.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli/cli_util.hpp"

namespace quadevo::test {
namespace {

namespace fs = std::filesystem;

// A 2-generation run of 4 bacteria with 1 s episodes: a run directory to add.
fs::path tiny_run(const fs::path& dir) {
  write_text(dir / "tiny.toml",
             "seed = 3\n[bp]\nindividuals = 4\ngenerations = 1\nclones = 2\ninfections = 1\n"
             "[genome]\njoints_max = 2\nneurons_max = 2\n[episode]\nseconds = 1.0\n");
  const auto r = run_quadevo("evolve --config " + (dir / "tiny.toml").string() + " --out " + (dir / "run").string() +
                             " --workers 1");
  EXPECT_EQ(r.status, 0) << r.err;
  return dir / "run";
}

// A library in `dir` of the tiny run's best under each of `labels`; its path.
std::string tiny_library(const fs::path& dir, std::initializer_list<const char*> labels) {
  const fs::path run = tiny_run(dir);
  const std::string lib = (dir / "lib.json").string();
  for (const char* label : labels)
    EXPECT_EQ(run_quadevo("library add " + lib + " " + run.string() + " --label " + label).status, 0) << label;
  return lib;
}

const char* kCourse = "'course:flat(0.5m),rough(0.5m),slope:14(0.5m)'";

}  // namespace

// A library committed beside its runs must name them the same on another
// machine: source.run is the directory as given, not made absolute.
TEST(LibraryCli, AddRecordsTheRunDirectoryAsGiven) {
  const fs::path dir = scratch_dir("library_relative");
  const fs::path run = tiny_run(dir);
  const auto r = run_shell("cd " + dir.string() + " && " + std::string(QUADEVO_BINARY) +
                           " library add rel.json ./run/ --label flat");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(dir / "rel.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("entries").at(0).at("source").at("run"), "run");
  ASSERT_EQ(run_quadevo("library add " + (dir / "abs.json").string() + " " + run.string() + " --label flat").status, 0);
  std::ifstream abs_in(dir / "abs.json");
  EXPECT_EQ(nlohmann::json::parse(abs_in).at("entries").at(0).at("source").at("run"), run.string());
}

TEST(LibraryCli, AddShowAndAdapt) {
  const fs::path dir = scratch_dir("library");
  const fs::path run = tiny_run(dir);
  const std::string lib = (dir / "lib.json").string();
  auto a = run_quadevo("library add " + lib + " " + run.string() + " --label flat");
  ASSERT_EQ(a.status, 0) << a.err;
  a = run_quadevo("library add " + lib + " " + run.string() + " --label rough");
  ASSERT_EQ(a.status, 0) << a.err;
  // The same label again needs --replace.
  a = run_quadevo("library add " + lib + " " + run.string() + " --label rough");
  EXPECT_EQ(a.status, 2);
  EXPECT_NE(a.err.find(lib + ": entries[1].label: expected a label that is not in the library yet (or --replace)"),
            std::string::npos)
      << a.err;
  EXPECT_EQ(run_quadevo("library add " + lib + " " + run.string() + " --label rough --replace").status, 0);
  a = run_quadevo("library add " + lib + " " + run.string() + " --label hills");
  EXPECT_EQ(a.status, 2);
  EXPECT_NE(a.err.find("--label: expected"), std::string::npos) << a.err;

  const auto show = run_quadevo("library show " + lib + " --json");
  ASSERT_EQ(show.status, 0) << show.err;
  const auto j = nlohmann::json::parse(show.out);
  ASSERT_EQ(j.at("entries").size(), 2u);
  EXPECT_EQ(j["entries"][1]["label"], "rough");
  EXPECT_EQ(j["entries"][1]["class"], "rough");
  EXPECT_GT(j["entries"][0]["neurons"].get<int>(), 0);
  EXPECT_EQ(run_quadevo("library show " + lib).status, 0);

  const std::string trace = (dir / "trace.csv").string();
  const auto ad = run_quadevo("adapt " + lib + " --terrain " + kCourse + " --seconds 3 --trace " + trace);
  ASSERT_EQ(ad.status, 0) << ad.err;
  const auto r = nlohmann::json::parse(ad.out);
  for (const char* key : {"distance", "tilt", "fell", "switches", "estimator", "active_neurons"}) {
    EXPECT_TRUE(r.contains(key)) << key;
  }
  EXPECT_TRUE(r["switches"].is_array());
  // crossed: no fall and the torso 0.5 m onto the last segment (which starts at 1 m here).
  ASSERT_TRUE(r["crossed"].is_boolean());
  EXPECT_EQ(r["crossed"].get<bool>(), !r["fell"].get<bool>() && r["distance"].get<double>() >= 1.0 + 0.5) << ad.out;
  EXPECT_TRUE(r["estimator"].contains("accuracy"));
  EXPECT_EQ(r["estimator"]["per_segment"].size(), 3u);
  EXPECT_GT(r["active_neurons"]["mean"].get<double>(), 0.0);
  EXPECT_EQ(r["active_neurons"]["per_second"].size(), 3u);
  const std::string csv = slurp(trace);
  EXPECT_EQ(csv.substr(0, 6), "t,x,y,");
  EXPECT_NE(csv.find("estimate_class"), std::string::npos);

  const auto only = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --only rough");
  ASSERT_EQ(only.status, 0) << only.err;
  EXPECT_EQ(nlohmann::json::parse(only.out)["mode"], "single");
  EXPECT_TRUE(nlohmann::json::parse(only.out)["crossed"].is_null()) << "no course, nothing to cross";
  fs::remove_all(dir);
}

TEST(LibraryCli, BadLibrariesExitWithStatus2AndTheirMessage) {
  const fs::path dir = scratch_dir("bad_library");
  const std::string lib = (dir / "lib.json").string();
  write_text(lib, "{\"format\": \"quadevo-controller-library\", \"version\": 1, \"entries\": [");
  auto r = run_quadevo("library show " + lib);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("quadevo: error: " + lib + ": expected valid JSON"), std::string::npos) << r.err;

  write_text(lib, R"({"format": "quadevo-controller-library", "version": 1,
                     "entries": [{"label": "rough", "genome_file": "missing.json"}]})");
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(lib + ": entries[0].genome_file: expected an existing genome file, got '" +
                       (dir / "missing.json").string() + "' (missing)"),
            std::string::npos)
      << r.err;

  write_text(dir / "bad.json", R"({"format": "quadevo-genome", "version": 1, "joints": []})");
  write_text(lib, R"({"format": "quadevo-controller-library", "version": 1,
                     "entries": [{"label": "rough", "genome_file": "bad.json"}]})");
  r = run_quadevo("library show " + lib);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(lib + ": entries[0].genome_file: " + (dir / "bad.json").string() + ": joints: expected"),
            std::string::npos)
      << r.err;

  r = run_quadevo("adapt " + (dir / "nothing.json").string() + " --terrain flat");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nothing.json: expected an existing controller library file"), std::string::npos) << r.err;

  r = run_quadevo("library add " + lib + " " + (dir / "no-run").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no-run: expected a run directory"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(LibraryCli, AdaptRejectsBadFlags) {
  const fs::path dir = scratch_dir("adapt_flags");
  const std::string lib = tiny_library(dir, {"flat"});
  auto r = run_quadevo("adapt " + lib + " --terrain 'course:flat(3m),hills(2m)'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--terrain: course segment 2: expected"), std::string::npos) << r.err;
  r = run_quadevo("adapt " + lib + " --terrain flat --only rough");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--only: expected a label of " + lib + " (flat), got 'rough'"), std::string::npos) << r.err;
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --engine bullet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--engine: expected ode or mujoco, got 'bullet'"), std::string::npos) << r.err;
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --engine mujoco");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["engine"], "mujoco");
  // The reality gap reaches the adaptive loop: a delay longer than the
  // episode leaves the robot in its stance, a bad value exits 2.
  const auto ideal = nlohmann::json::parse(run_quadevo("adapt " + lib + " --terrain flat --seconds 1").out);
  const auto held = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --delay 100");
  ASSERT_EQ(held.status, 0) << held.err;
  const auto h = nlohmann::json::parse(held.out);
  EXPECT_EQ(h["reality_gap"]["control_delay_samples"], 100);
  EXPECT_NE(h["distance"], ideal["distance"]);
  EXPECT_LT(std::fabs(h["distance"].get<double>()), 0.01) << h.dump();
  EXPECT_EQ(run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --contact-error 2").status, 2);
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 0");
  EXPECT_EQ(r.status, 2);
  // A replay page without the viewer's files: status 2, saying how to install them, and no page.
  const std::string html = (dir / "adapt.html").string();
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --html " + html + " --viewer " + (dir / "no-viewer").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("expected three.js for the 3D replay"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("npm ci --prefix"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(html));
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --handover warm");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--handover: expected shared, fresh or running, got 'warm'"), std::string::npos) << r.err;
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --handover running");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["params"]["handover"], "running");
  EXPECT_EQ(ideal["params"]["handover"], "shared") << "the default";
  EXPECT_EQ(ideal["params"]["stand_before_steeper_seconds"], 0.0) << "the default: off";
  EXPECT_EQ(ideal["params"]["crest_to_gentler_slope"], false);
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --crest-to-gentler");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("crest_to_gentler_slope: expected false without hold_steeper_slope (--hold-steeper)"),
            std::string::npos) << r.err;
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --stand-before-steeper 1.5 --hold-steeper --crest-to-gentler");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["params"]["stand_before_steeper_seconds"], 1.5);
  EXPECT_EQ(nlohmann::json::parse(r.out)["params"]["crest_to_gentler_slope"], true);
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --stand-before-steeper -1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("stand_before_steeper_seconds"), std::string::npos) << r.err;
  EXPECT_EQ(ideal["params"]["stand_on_pitch_deg"], 0.0) << "the default: off";
  EXPECT_EQ(ideal["params"]["stand_crouch_rad"], 0.0);
  EXPECT_FALSE(ideal["params"].contains("rough_floor_deg")) << "removed (docs/adaptive.md#removed-keys)";
  EXPECT_EQ(ideal["settings"], "built-in");
  EXPECT_EQ(ideal["pitch_reflexes"], 0);
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --stand-on-pitch 10");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("stand_on_pitch_deg: expected 0 without stand_before_steeper_seconds"), std::string::npos) << r.err;
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --stand-before-steeper 1.5 --stand-on-pitch 10 --stand-crouch 0.2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["params"]["stand_on_pitch_deg"], 10.0);
  EXPECT_EQ(nlohmann::json::parse(r.out)["params"]["stand_crouch_rad"], 0.2);
  EXPECT_EQ(ideal["params"]["crest_hold_seconds"], 0.0) << "the default: off";
  EXPECT_EQ(ideal["crest_timeouts"], 0);
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --crest-hold 8");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("crest_hold_seconds: expected 0 without hold_steeper_slope (--hold-steeper)"), std::string::npos)
      << r.err;
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --hold-steeper --crest-hold 8");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["params"]["crest_hold_seconds"], 8.0);
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --stand-crouch 1.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("stand_crouch_rad"), std::string::npos) << r.err;
  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --rough-floor 0.3");
  EXPECT_EQ(r.status, 2) << "--rough-floor was removed";
  r = run_quadevo("adapt " + lib + " --terrain flat --rough-enter-factor 1.2 --rough-exit-factor 1.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("rough_exit_factor"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// --adapt-config FILE sets the controller from a run config's [adapt]
// section: the same params as the flags it stands for, exclusive with them,
// every key checked; and configs/adapt/slope-courses.toml replays a course D
// of docs/results/adapt-tune-3/test/hand-chosen.json bit for bit.
TEST(LibraryCli, AdaptConfigFileSetsTheControllerAsItsFlagsDo) {
  const fs::path src(QUADEVO_SOURCE_DIR);
  const std::string lib = (src / "configs/library/library.json").string();
  const std::string file = (src / "configs/adapt/slope-courses.toml").string();
  const std::string flags = " --incline-window 0.5 --slope-from-rough-dwell 0.3 --hold-steeper --crest-to-gentler "
                            "--crest-hold 8 --handover fresh --stand-before-steeper 1.5 --stand-on-pitch 10 --stand-crouch 0.2";
  // Flags over the built-in defaults: a library that carries no settings.
  const std::string bare = (src / "tests/data/library/library.json").string();
  auto by_flags = run_quadevo("adapt " + bare + " --terrain flat --seconds 0.5" + flags);
  ASSERT_EQ(by_flags.status, 0) << by_flags.err;
  auto by_file = run_quadevo("adapt " + bare + " --terrain flat --seconds 0.5 --adapt-config " + file);
  ASSERT_EQ(by_file.status, 0) << by_file.err;
  const auto jf = nlohmann::json::parse(by_file.out);
  EXPECT_EQ(jf["params"], nlohmann::json::parse(by_flags.out)["params"]);
  EXPECT_EQ(jf["adapt_config"], file);
  EXPECT_EQ(jf["params"]["crest_hold_seconds"], 8.0) << "not the defaults";

  auto both = run_quadevo("adapt " + lib + " --terrain flat --seconds 0.5 --adapt-config " + file + " --hold-steeper");
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.err.find("--adapt-config: expected no flag that sets the same keys beside it, got --hold-steeper"),
            std::string::npos) << both.err;
  const fs::path dir = scratch_dir("adapt-config");
  write_text(dir / "bad.toml", "[adapt]\ncrest_hold_seconds = 8.0\n");
  auto bad = run_quadevo("adapt " + lib + " --terrain flat --seconds 0.5 --adapt-config " + (dir / "bad.toml").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("bad.toml: adapt.crest_hold_seconds: expected 0 without adapt.hold_steeper_slope"), std::string::npos)
      << bad.err;
  write_text(dir / "typo.toml", "[adapt]\ncrest_hold = 8.0\n");
  bad = run_quadevo("adapt " + lib + " --terrain flat --seconds 0.5 --adapt-config " + (dir / "typo.toml").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("typo.toml: adapt.crest_hold"), std::string::npos) << bad.err;
  bad = run_quadevo("adapt " + lib + " --terrain flat --seconds 0.5 --adapt-config " + (dir / "none.toml").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("none.toml"), std::string::npos) << bad.err;

  // A crossed course D of the committed test walk with these settings.
  const nlohmann::json hand_chosen = nlohmann::json::parse(slurp(src / "docs/results/adapt-tune-3/test/hand-chosen.json"));
  ASSERT_EQ(hand_chosen["adapt_config"], "configs/adapt/slope-courses.toml");
  nlohmann::json committed;
  for (const auto& e : hand_chosen["episodes"])
    if (e["course"] == "D" && e["crossed"] == true) { committed = e; break; }
  ASSERT_FALSE(committed.is_null());
  auto replay = run_quadevo("adapt " + lib + " --terrain '" + committed["terrain"].get<std::string>() +
                            "' --seconds 60 --seed " + std::to_string(committed["seed"].get<int>()) + " --adapt-config " + file);
  ASSERT_EQ(replay.status, 0) << replay.err;
  const auto jr = nlohmann::json::parse(replay.out);
  EXPECT_EQ(jr["distance"].get<double>(), committed["distance"].get<double>());
  EXPECT_EQ(jr["tilt"].get<double>(), committed["tilt"].get<double>());
  EXPECT_EQ(jr["crossed"], true);
  EXPECT_EQ(jr["switches"].size(), committed["switches"].get<std::size_t>());
  EXPECT_EQ(jr["params"], hand_chosen["params"]);
}

// The shipped library carries the settings the search chose
// (docs/results/adapt-tune-3): `quadevo adapt configs/library/library.json`
// with no flag uses them and walks a committed test course of
// docs/results/adapt-tune-3/test/tuned.json bit for bit; a flag given
// replaces its key alone; --adapt-config replaces them all.
TEST(LibraryCli, TheShippedLibraryCarriesTheTunedSettingsAndWalksTheReportedCourse) {
  const fs::path src(QUADEVO_SOURCE_DIR);
  const std::string lib = (src / "configs/library/library.json").string();
  const nlohmann::json tuned = nlohmann::json::parse(slurp(src / "docs/results/adapt-tune-3/test/tuned.json"));
  const nlohmann::json want = tuned["params"];
  const nlohmann::json shipped = nlohmann::json::parse(slurp(lib));
  EXPECT_EQ(shipped["controller"], want) << "the library holds the search's choice";

  nlohmann::json episode;
  for (const auto& e : tuned["episodes"])
    if (e["course"] == "D" && e["crossed"] == true) { episode = e; break; }
  ASSERT_FALSE(episode.is_null());
  auto r = run_quadevo("adapt " + lib + " --terrain '" + episode["terrain"].get<std::string>() + "' --seconds 60 --seed " +
                       std::to_string(episode["seed"].get<int>()));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["settings"], "library");
  EXPECT_EQ(j["params"], want);
  EXPECT_EQ(j["distance"].get<double>(), episode["distance"].get<double>());
  EXPECT_EQ(j["tilt"].get<double>(), episode["tilt"].get<double>());
  EXPECT_EQ(j["crossed"], true);
  EXPECT_EQ(j["switches"].size(), episode["switches"].get<std::size_t>());

  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 0.5 --blend 0.25");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto flagged = nlohmann::json::parse(r.out);
  EXPECT_EQ(flagged["settings"], "library and flags");
  nlohmann::json one = want;
  one["blend_seconds"] = 0.25;
  EXPECT_EQ(flagged["params"], one) << "the flag replaces its key, the rest are the library's";

  r = run_quadevo("adapt " + lib + " --terrain flat --seconds 0.5 --adapt-config " + (src / "configs/adapt/slope-courses.toml").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["settings"], "--adapt-config");
  EXPECT_EQ(nlohmann::json::parse(r.out)["params"]["crest_hold_seconds"], 8.0);
}

// quadevo library controller: puts a settings file's [adapt] keys into a
// library (written aside, then renamed) and --clear takes them out; bad
// settings exit 2 naming the file and key.
TEST(LibraryCli, LibraryControllerSetsAndClearsTheSettings) {
  const fs::path src(QUADEVO_SOURCE_DIR);
  const fs::path dir = scratch_dir("library-controller");
  const std::string lib = (dir / "lib.json").string();
  fs::copy_file(src / "tests/data/library/library.json", lib);
  auto r = run_quadevo("library controller " + lib + " --adapt-config " + (src / "configs/adapt/slope-courses.toml").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("with the controller's settings"), std::string::npos) << r.out;
  auto a = run_quadevo("adapt " + lib + " --terrain flat --seconds 0.5");
  ASSERT_EQ(a.status, 0) << a.err;
  auto b = run_quadevo("adapt " + (src / "tests/data/library/library.json").string() + " --terrain flat --seconds 0.5 --adapt-config " +
                       (src / "configs/adapt/slope-courses.toml").string());
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(nlohmann::json::parse(a.out)["params"], nlohmann::json::parse(b.out)["params"]);
  EXPECT_EQ(nlohmann::json::parse(a.out)["distance"], nlohmann::json::parse(b.out)["distance"]);
  r = run_quadevo("library controller " + lib + " --clear");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(slurp(lib)).contains("controller"));
  EXPECT_EQ(nlohmann::json::parse(run_quadevo("adapt " + lib + " --terrain flat --seconds 0.5").out)["settings"], "built-in");

  write_text(dir / "bad.json", slurp(src / "configs/library/library.json"));
  nlohmann::json j = nlohmann::json::parse(slurp(dir / "bad.json"));
  j["controller"]["dwell_seconds"] = -1.0;
  write_text(dir / "bad.json", j.dump());
  r = run_quadevo("adapt " + (dir / "bad.json").string() + " --terrain flat --seconds 0.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.json: controller.dwell_seconds: expected a number in [0, 60]"), std::string::npos) << r.err;
  j["controller"].erase("dwell_seconds");
  j["controller"]["rough_floor_deg"] = 0.3;  // a removed key, at its old default: refused, as in [adapt]
  write_text(dir / "bad.json", j.dump());
  r = run_quadevo("adapt " + (dir / "bad.json").string() + " --terrain flat --seconds 0.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.json: controller.rough_floor_deg: expected no such key: it was removed"), std::string::npos) << r.err;
  j["controller"]["rough_floor_deg"] = 0.0;  // at the value now built in it reads as absent
  write_text(dir / "bad.json", j.dump());
  EXPECT_EQ(run_quadevo("adapt " + (dir / "bad.json").string() + " --terrain flat --seconds 0.5").status, 0);
  j["controller"]["no_such_key"] = 1.0;
  write_text(dir / "bad.json", j.dump());
  r = run_quadevo("adapt " + (dir / "bad.json").string() + " --terrain flat --seconds 0.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.json: controller.no_such_key: expected a key of the controller's settings"), std::string::npos) << r.err;
  r = run_quadevo("library controller " + lib);
  EXPECT_EQ(r.status, 2);

  // Written elsewhere (--out), a library that names genome files embeds them, so that it loads there.
  fs::create_directories(dir / "from");
  fs::create_directories(dir / "to");
  auto g = run_quadevo("genome random --seed 3");
  ASSERT_EQ(g.status, 0) << g.err;
  write_text(dir / "from" / "g.json", g.out);
  write_text(dir / "from" / "lib.json",
             R"({"format": "quadevo-controller-library", "version": 1, "entries": [{"label": "flat", "genome_file": "g.json"}]})");
  r = run_quadevo("library controller " + (dir / "from" / "lib.json").string() + " --adapt-config " +
                  (src / "configs/adapt/slope-courses.toml").string() + " --out " + (dir / "to" / "lib.json").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(slurp(dir / "to" / "lib.json"))["entries"][0].contains("genome_file"));
  EXPECT_EQ(run_quadevo("library show " + (dir / "to" / "lib.json").string()).status, 0);

  // A removed key at another value than the built-in one, where it would drive the controller.
  write_text(dir / "old.toml", "[adapt]\nrough_floor_deg = 0.3\n");
  for (const std::string& cmd : {"adapt " + lib + " --terrain flat --seconds 0.5 --adapt-config " + (dir / "old.toml").string(),
                                 "library controller " + lib + " --adapt-config " + (dir / "old.toml").string()}) {
    r = run_quadevo(cmd);
    EXPECT_EQ(r.status, 2) << cmd;
    EXPECT_NE(r.err.find("old.toml: adapt.rough_floor_deg: expected no such key: it was removed"), std::string::npos) << r.err;
  }
  fs::remove_all(dir);
}

}  // namespace quadevo::test

namespace quadevo::test {
namespace {

// Two courses of two seeds each, 3 s episodes: the smallest set with every form of seeds.
const char* kTinySet =
    "set = \"tiny\"\nseconds = 3.0\n"
    "[[course]]\nname = \"A\"\nterrain = \"course:flat(0.5m),rough:seed={seed}(0.5m),flat(0.5m),rough:seed={seed+5000}(0.5m)\"\n"
    "seeds = [11, 12]\n"
    "[[course]]\nname = \"C\"\nterrain = \"course:flat(0.5m),rough:seed={seed}(0.5m),slope:14(0.5m)\"\n"
    "seeds = { first = 21, count = 2 }\n";

}  // namespace

TEST(AdaptCourses, EachEpisodeIsTheSingleEpisodeAndTheSummaryCountsThem) {
  const fs::path dir = scratch_dir("adapt_courses");
  const std::string lib = tiny_library(dir, {"flat", "rough"});
  const std::string set = (dir / "tiny.toml").string();
  write_text(set, kTinySet);
  const auto two = run_quadevo("adapt " + lib + " --courses " + set + " --workers 2");
  ASSERT_EQ(two.status, 0) << two.err;
  // The same bytes on one worker.
  const auto one = run_quadevo("adapt " + lib + " --courses " + set + " --workers 1");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  const auto j = nlohmann::json::parse(two.out);
  EXPECT_EQ(j["set"], "tiny");
  EXPECT_EQ(j["mode"], "adaptive");
  ASSERT_EQ(j["episodes"].size(), 4u);
  const std::vector<std::pair<std::string, int>> expect = {{"A", 11}, {"A", 12}, {"C", 21}, {"C", 22}};
  for (std::size_t i = 0; i < expect.size(); ++i) {
    const auto& e = j["episodes"][i];
    EXPECT_EQ(e["course"], expect[i].first);
    EXPECT_EQ(e["seed"], expect[i].second);
    // Each is `quadevo adapt --terrain T --seed S --seconds 3`, bit for bit.
    const auto single = run_quadevo("adapt " + lib + " --terrain '" + e["terrain"].get<std::string>() + "' --seed " +
                                    std::to_string(expect[i].second) + " --seconds 3");
    ASSERT_EQ(single.status, 0) << single.err;
    const auto s = nlohmann::json::parse(single.out);
    EXPECT_EQ(e["distance"], s["distance"]) << i;
    EXPECT_EQ(e["fitness"], s["fitness"]) << i;
    EXPECT_EQ(e["crossed"], s["crossed"]) << i;
    EXPECT_EQ(e["fell"], s["fell"]) << i;
    EXPECT_EQ(e["switches"].get<std::size_t>(), s["switches"].size()) << i;
    EXPECT_EQ(e["accuracy"], s["estimator"]["accuracy"]) << i;
  }
  EXPECT_NE(j["episodes"][0]["terrain"].get<std::string>().find("seed=5011"), std::string::npos) << "{seed+5000}";
  // The summary: per course, then "all", counted from the episodes.
  ASSERT_EQ(j["summary"].size(), 3u);
  EXPECT_EQ(j["summary"][2]["course"], "all");
  for (std::size_t c = 0; c < 2; ++c) {
    const auto& s = j["summary"][c];
    int crossed = 0, fell = 0;
    double distance = 0.0;
    for (std::size_t i = 2 * c; i < 2 * c + 2; ++i) {
      crossed += j["episodes"][i]["crossed"].get<bool>();
      fell += j["episodes"][i]["fell"].get<bool>();
      distance += j["episodes"][i]["distance"].get<double>();
    }
    EXPECT_EQ(s["episodes"], 2);
    EXPECT_EQ(s["crossed"], crossed);
    EXPECT_EQ(s["fell"], fell);
    EXPECT_NEAR(s["mean_distance"].get<double>(), distance / 2, 1e-12);
  }
  // --only: the single-gait baseline over the same set.
  const auto only = run_quadevo("adapt " + lib + " --courses " + set + " --only rough --workers 2");
  ASSERT_EQ(only.status, 0) << only.err;
  EXPECT_EQ(nlohmann::json::parse(only.out)["mode"], "single");
  EXPECT_EQ(nlohmann::json::parse(only.out)["only"], "rough");
  fs::remove_all(dir);
}

TEST(AdaptCourses, BadSetsAndFlagsExitWithStatus2) {
  const fs::path dir = scratch_dir("adapt_courses_bad");
  const std::string lib = tiny_library(dir, {"flat"});
  const std::string set = (dir / "tiny.toml").string();
  write_text(set, kTinySet);
  const std::string multi = (dir / "sets.toml").string();
  write_text(multi, "[train]\nseconds = 1.0\n[[train.course]]\nname = \"A\"\nterrain = \"rough:seed={seed}\"\nseeds = [5]\n"
                    "[test]\n[[test.course]]\nname = \"A\"\nterrain = \"rough:seed={seed}\"\nseeds = [6]\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--courses " + set + " --terrain flat", "--terrain: expected exactly one of --terrain SPEC and --courses"},
      {"", "--terrain: expected exactly one of --terrain SPEC and --courses FILE[#SET], got neither"},
      {"--courses " + set + " --seed 3", "--courses: expected no --seed beside it"},
      {"--courses " + set + " --seconds 3", "--courses: expected no --seconds beside it"},
      {"--terrain flat --workers 2", "--workers: expected --courses beside it"},
      {"--courses " + set + "#other", set + ": set: expected \"other\""},
      {"--courses " + multi, multi + ": expected FILE#SET naming one of the file's sets (test, train), got no #SET"},
      {"--courses " + multi + "#nope", multi + ": nope: expected one of the file's sets (test, train), got no such set"},
      {"--courses " + (dir / "missing.toml").string(), "missing.toml"},
  };
  for (const auto& [flags, message] : cases) {
    const auto r = run_quadevo("adapt " + lib + " " + flags);
    EXPECT_EQ(r.status, 2) << flags << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << flags << ": " << r.err;
  }
  const auto picked = run_quadevo("adapt " + lib + " --courses " + multi + "#train --workers 1");
  ASSERT_EQ(picked.status, 0) << picked.err;
  EXPECT_EQ(nlohmann::json::parse(picked.out)["episodes"][0]["seed"], 5);
  // Bad files: each names the file and the field.
  const std::vector<std::pair<std::string, std::string>> files = {
      {"[[course]]\nname = \"A\"\nterrain = \"rough:seed={sed}\"\nseeds = [1]\n",
       ": course[0].terrain: expected {seed} or {seed+N} in \"rough:seed={sed}\", got {sed}"},
      {"[[course]]\nname = \"A\"\nterrain = \"hills\"\nseeds = [1]\n", ": course[0].terrain"},
      {"[[course]]\nname = \"A\"\nterrain = \"flat\"\nseeds = [1, 1]\n", ": course[0].seeds: expected"},
      {"[[course]]\nname = \"A\"\nterrain = \"flat\"\nseeds = { first = 1 }\n", ": course[0].seeds.count: expected"},
      {"[[course]]\nname = \"A\"\nterrain = \"flat\"\nseeds = [1]\n[[course]]\nname = \"A\"\nterrain = \"flat\"\nseeds = [2]\n",
       ": course[1].name: expected a name no other course of the set has"},
      {"seconds = -1\n[[course]]\nname = \"A\"\nterrain = \"flat\"\nseeds = [1]\n", ": seconds: expected"},
      {"[[course]]\nname = \"A\"\nterrain = \"flat\"\nseed = [1]\n", ": course[0].seed: expected a known key"},
  };
  const std::string bad = (dir / "bad.toml").string();
  for (const auto& [text, message] : files) {
    write_text(bad, text);
    const auto r = run_quadevo("adapt " + lib + " --courses " + bad);
    EXPECT_EQ(r.status, 2) << text << r.err;
    EXPECT_NE(r.err.find(bad + message), std::string::npos) << text << r.err;
  }
  fs::remove_all(dir);
}

}  // namespace quadevo::test

namespace quadevo::test {

// A course set of 2 s episodes: course A (a short flat/rough/flat course) on `seeds`, then `more` courses.
std::string tiny_course_set(const fs::path& file, const std::string& seeds, const std::string& more = "") {
  write_text(file.string(), "seconds = 2.0\n[[course]]\nname = \"A\"\nterrain = \"course:flat(0.3m),rough:seed={seed}(0.5m),flat(0.5m)\"\n"
                            "seeds = " + seeds + "\n" + more);
  return file.string();
}

TEST(AdaptTune, ResumesAfterAKillToTheSameBytesOnAnyWorkersAndItsChoiceLoads) {
  const fs::path dir = scratch_dir("adapt_tune");
  const std::string lib = tiny_library(dir, {"flat", "rough"});
  const std::string train = tiny_course_set(dir / "train.toml", "[11, 12]");
  const std::string validation = tiny_course_set(dir / "validation.toml", "[31]");
  const std::string search = "adapt tune " + lib + " --courses " + train + " --validate " + validation +
                             " --generations 2 --population 5 --finalists 2 --out ";
  const fs::path a = dir / "a", b = dir / "b";
  const auto whole = run_quadevo(search + a.string() + " --workers 2");
  ASSERT_EQ(whole.status, 0) << whole.err;
  // Killed right after generation 0 was saved, then the same command again, on another worker count.
  const auto killed = run_shell("QUADEVO_TEST_TUNE_EXIT_AFTER=0 " + std::string(QUADEVO_BINARY) + " " + search + b.string() + " --workers 1");
  EXPECT_EQ(killed.status, 137) << killed.err;
  EXPECT_FALSE(fs::exists(b / "finished.json"));
  EXPECT_TRUE(fs::exists(b / "checkpoint.json"));
  const auto resumed = run_quadevo(search + b.string() + " --workers 2");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  for (const char* file : {"tune.json", "candidates.csv", "validation.csv", "adapt.toml", "library.json", "finished.json"})
    EXPECT_EQ(slurp(a / file), slurp(b / file)) << file;
  // Finished, it keeps finished.json, not its checkpoint; the command again only prints the record.
  EXPECT_FALSE(fs::exists(a / "checkpoint.json"));
  const auto again = run_quadevo(search + a.string() + " --workers 2");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out), nlohmann::json::parse(whole.out));
  const auto out = nlohmann::json::parse(whole.out);
  EXPECT_EQ(out["candidates"], 15);  // generations 0, 1 and 2 of 5
  // candidates.csv: a header and a row per candidate; validation.csv: the finalists and the start.
  const std::string csv = slurp(a / "candidates.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 16);
  EXPECT_NE(slurp(a / "validation.csv").find("\nstart,"), std::string::npos);
  // The chosen settings load as adapt's --adapt-config, to the same values.
  const auto replay = run_quadevo("adapt " + lib + " --terrain flat --seconds 1 --adapt-config " + (a / "adapt.toml").string());
  ASSERT_EQ(replay.status, 0) << replay.err;
  const auto params = nlohmann::json::parse(replay.out)["params"];
  for (const auto& [key, value] : out["settings"].items()) EXPECT_EQ(params[key], value) << key;
  // DIR/library.json carries them: with no flag, quadevo adapt uses the same.
  const auto carried = run_quadevo("adapt " + (a / "library.json").string() + " --terrain flat --seconds 1");
  ASSERT_EQ(carried.status, 0) << carried.err;
  EXPECT_EQ(nlohmann::json::parse(carried.out)["settings"], "library");
  EXPECT_EQ(nlohmann::json::parse(carried.out)["params"], params);
  EXPECT_EQ(nlohmann::json::parse(carried.out)["distance"], nlohmann::json::parse(replay.out)["distance"]);
  // Another search in the same directory is refused, naming its record.
  const auto other = run_quadevo(search + a.string() + " --seed 2");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find((a / "tune.json").string() + ": expected the same search"), std::string::npos) << other.err;
  const auto bad_rule = run_quadevo("adapt tune " + lib + " --courses " + train + " --validate " + validation +
                                    " --choose-by best --out " + (dir / "c").string());
  EXPECT_EQ(bad_rule.status, 2);
  EXPECT_NE(bad_rule.err.find("--choose-by: expected every-course or all, got 'best'"), std::string::npos) << bad_rule.err;
  const auto small = run_quadevo("adapt tune " + lib + " --courses " + train + " --validate " + validation +
                                 " --population 4 --out " + (dir / "c").string());
  EXPECT_EQ(small.status, 2);
  EXPECT_NE(small.err.find("--population: expected at least 5"), std::string::npos) << small.err;
  fs::remove_all(dir);
}

// Per validation course, a candidate at least as good as b: more crossings, or as many and no less distance.
bool at_least(const nlohmann::json& a, const nlohmann::json& b) {
  return a["crossed"].get<int>() > b["crossed"].get<int>() ||
         (a["crossed"] == b["crossed"] && a["mean_distance"].get<double>() >= b["mean_distance"].get<double>());
}

// --choose-by every-course (the default) walks each library entry alone on
// the validation set and chooses the finalist that is at least as good as
// the best of them on the most courses, then the best over the whole set;
// --choose-by all only the latter. Checked against the per-course numbers
// that finished.json records.
TEST(AdaptTune, EveryCourseChoosesByTheCoursesOnWhichItMatchesTheBestSingleEntry) {
  const fs::path dir = scratch_dir("adapt_tune_choice");
  const std::string lib = tiny_library(dir, {"flat", "rough"});
  const std::string train = tiny_course_set(dir / "train.toml", "[11, 12]");
  const std::string validation =
      tiny_course_set(dir / "validation.toml", "[31, 32]", "[[course]]\nname = \"B\"\nterrain = \"flat\"\nseeds = [33]\n");
  const std::string search = "adapt tune " + lib + " --courses " + train + " --validate " + validation +
                             " --generations 1 --population 6 --finalists 4 --workers 2 --out ";
  const auto every = run_quadevo(search + (dir / "every").string());
  ASSERT_EQ(every.status, 0) << every.err;
  const auto done = nlohmann::json::parse(slurp(dir / "every" / "finished.json"));
  ASSERT_EQ(done["single_entries"].size(), 2u) << "flat and rough, each alone";
  const auto& singles = done["single_entries"];
  EXPECT_EQ(singles[0]["only"], "flat");
  const auto score = [](const nlohmann::json& row) {
    const auto& all = row["validation"].back();
    return -(all["crossed"].get<double>() + all["mean_distance"].get<double>() / 100.0);
  };
  int best_matched = -1;
  for (const auto& row : done["finalists"]) {
    int matched = 0;
    for (std::size_t c = 0; c < 2; ++c) {  // A and B; the last summary is "all"
      const nlohmann::json* best = &singles[0]["validation"][c];
      if (!at_least(*best, singles[1]["validation"][c])) best = &singles[1]["validation"][c];
      matched += at_least(row["validation"][c], *best) ? 1 : 0;
    }
    EXPECT_EQ(row["courses_matched"], matched) << row["finalist"];
    best_matched = std::max(best_matched, matched);
  }
  const auto chosen_row = [](const nlohmann::json& d) {
    for (const auto& row : d["finalists"])
      if (row["finalist"] == d["chosen"]) return row;
    return nlohmann::json();
  };
  const nlohmann::json chosen = chosen_row(done);
  ASSERT_FALSE(chosen.is_null());
  EXPECT_EQ(chosen["courses_matched"], best_matched);
  for (const auto& row : done["finalists"])
    if (row["courses_matched"] == best_matched) EXPECT_LE(score(chosen), score(row)) << row["finalist"];
  EXPECT_NE(slurp(dir / "every" / "validation.csv").find("train_score,courses_matched,score"), std::string::npos);
  EXPECT_NE(slurp(dir / "every" / "tune.json").find("\"choose_by\": \"every-course\""), std::string::npos);

  const auto all = run_quadevo(search + (dir / "all").string() + " --choose-by all");
  ASSERT_EQ(all.status, 0) << all.err;
  const auto by_all = nlohmann::json::parse(slurp(dir / "all" / "finished.json"));
  EXPECT_FALSE(by_all.contains("single_entries"));
  const nlohmann::json chosen_all = chosen_row(by_all);
  ASSERT_FALSE(chosen_all.is_null());
  for (const auto& row : by_all["finalists"]) EXPECT_LE(score(chosen_all), score(row)) << row["finalist"];
  EXPECT_EQ(slurp(dir / "all" / "candidates.csv"), slurp(dir / "every" / "candidates.csv")) << "the same search";
  // A record from before --choose-by has no rule: it is one of --choose-by all.
  std::string record = slurp(dir / "all" / "tune.json");
  const std::string rule = "  \"choose_by\": \"all\",\n";
  ASSERT_NE(record.find(rule), std::string::npos) << record;
  write_text(dir / "all" / "tune.json", record.erase(record.find(rule), rule.size()));
  EXPECT_EQ(run_quadevo(search + (dir / "all").string() + " --choose-by all").status, 0);
  const auto refused = run_quadevo(search + (dir / "all").string());
  EXPECT_EQ(refused.status, 2) << "the default rule is another search";
  fs::remove_all(dir);
}

}  // namespace quadevo::test

namespace quadevo::test {

// The oracle baseline switches where the torso passes onto the next segment,
// on the true ground, not the estimate; it is refused beside --only.
TEST(AdaptOracle, SwitchesAtTheSegmentBoundary) {
  const std::string lib = std::string(QUADEVO_SOURCE_DIR) + "/tests/data/library/library.json";
  const auto r = run_quadevo("adapt " + lib + " --terrain 'course:flat(1m),rough(2m)' --seconds 4 --oracle");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mode"], "oracle");
  ASSERT_GE(j["switches"].size(), 1u) << r.out;
  EXPECT_EQ(j["switches"][0]["to"], "rough");
  // One control sample (10 ms) after the torso passed x = 1 m, at well under 1 m/s.
  EXPECT_GE(j["switches"][0]["x"].get<double>(), 1.0);
  EXPECT_LT(j["switches"][0]["x"].get<double>(), 1.02);
  const auto estimated = nlohmann::json::parse(run_quadevo("adapt " + lib + " --terrain 'course:flat(1m),rough(2m)' --seconds 4").out);
  EXPECT_GT(estimated["switches"][0]["x"].get<double>(), j["switches"][0]["x"].get<double>()) << "the estimate needs its windows";
  const auto bad = run_quadevo("adapt " + lib + " --terrain flat --oracle --only flat");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--oracle: expected no --only beside it"), std::string::npos) << bad.err;
}

}  // namespace quadevo::test
