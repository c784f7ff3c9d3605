#pragma once
// The controller library (docs/formats.md#controller-library): several evolved
// genomes, each labelled with the ground condition it was evolved for. The
// adaptive controller (adapt/controller.hpp) switches between them.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/controller_settings.hpp"
#include "cpg/params.hpp"
#include "genome/genome.hpp"
#include "sim/terrain.hpp"

namespace quadevo {

// The ground classes the estimator tells apart (docs/adaptive.md).
enum class GroundClass : int { kFlat = 0, kRough = 1, kSlope = 2 };
constexpr int kGroundClasses = 3;
const char* to_string(GroundClass c);  // "flat", "rough", "slope"

// A condition: a class and, for kSlope, the incline (deg, positive = uphill
// along +x). What a label means, and what the estimator estimates.
struct Condition {
  GroundClass cls = GroundClass::kFlat;
  double slope_deg = 0.0;
};
// slope != 0 -> kSlope (with its angle); else rough -> kRough; else kFlat.
// Friction is not part of the class (the estimator does not sense it).
Condition condition_of(const TerrainSpec& terrain);
Condition condition_of(const CourseSegment& segment);

struct LibraryEntry {
  std::string label;        // a terrain spec without a course, e.g. "rough", "slope:14"
  Condition condition;      // condition_of(parse_terrain(label))
  Genome genome;
  nlohmann::json genome_meta;  // the genome file's meta (fitness, seed, terrain), null if none
  CpgParams cpg;            // the oscillator constants the genome was evolved with
  JointMapParams joint_map;
  nlohmann::json source;    // where it came from (run directory, config); carried along
  std::string genome_file;  // set when the entry names a genome file instead of embedding it
};

struct ControllerLibrary {
  std::vector<LibraryEntry> entries;
  // The controller's settings that go with these entries (what `quadevo adapt
  // tune` chose for them); `quadevo adapt` uses them unless told otherwise.
  std::optional<ControllerSettings> controller;
  int find(const std::string& label) const;  // index, or -1
};

// The limits a library genome is checked against: the widest a run config
// allows (joints 1..4, neurons 1..8, weights within [-100, 100]).
GenomeLimits library_limits();

// Throws InputError "<file>: <field>: expected ..., got ..." on any defect:
// bad JSON, wrong format/version, a missing or unknown key, a bad label, a
// duplicate label, an invalid embedded genome, or a genome_file that is
// missing or invalid (relative paths are relative to the library's folder).
ControllerLibrary load_library_file(const std::filesystem::path& path);
ControllerLibrary library_from_text(const std::string& text, const std::string& file,
                                    const std::filesystem::path& base_dir);
std::string library_to_text(const ControllerLibrary& library);

// An entry from a run directory: DIR/best.json checked against DIR/config.toml's
// limits, with that config's oscillator constants. An empty label takes the
// run's adapt.entry if it was evolved in the adaptive loop, else its
// terrain. Throws InputError naming the file and field.
LibraryEntry entry_from_run(const std::filesystem::path& dir, const std::string& label);

// Parse and check a label (a terrain spec without a course); InputError naming `where`.
Condition parse_label(const std::string& label, const std::string& where);

}  // namespace quadevo
