#pragma once
// `quadevo adapt tune` (docs/adaptive.md#tuning-the-controller): the adaptive
// controller's estimator and switching settings searched by pagmo's CMA-ES
// (bp/batch_cmaes.hpp) on a training course set, scored by crossings first,
// then distance; the search's best candidates, and the starting settings,
// walk a validation set, and the best of them there is written as an [adapt]
// file. The search directory is kept like a run's: written aside and renamed
// after every generation, resumed by the same command to the same bytes,
// whatever the worker count.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adapt/course_run.hpp"
#include "adapt/course_set.hpp"
#include "adapt/course_set_run.hpp"
#include "adapt/library.hpp"
#include "eval/world.hpp"

namespace quadevo {

// The searched keys of [adapt], each mapped from one coordinate u in [0, 1].
enum class TunedKind {
  kReal,      // lo + u (hi - lo)
  kOptional,  // u < 0.25: 0 (the key's off value); else lo + (u - 0.25) / 0.75 (hi - lo)
  kFraction,  // (lo + u (hi - lo)) times the key before it (an exit threshold below its enter one)
  kBool,      // u >= 0.5
  kHandover,  // thirds: shared, fresh, running
};
struct TunedKey {
  const char* key;  // the [adapt] key (docs/config.md)
  TunedKind kind;
  double lo, hi;
};
const std::vector<TunedKey>& tuned_keys();

// The settings a point stands for: `base` with every tuned key set from u,
// then the keys that only act with another (crest_to_gentler_slope and
// crest_hold_seconds with hold_steeper_slope; stand_on_pitch_deg and
// stand_crouch_rad with stand_before_steeper_seconds) set off without it.
AdaptOptions decode_tuned(const std::vector<double>& u, const AdaptOptions& base);
// A point that decodes to `options` (up to rounding; values clipped into the ranges).
std::vector<double> encode_tuned(const AdaptOptions& options);
// The tuned keys of `options` as an [adapt] TOML section, values exact.
std::string tuned_adapt_toml(const AdaptOptions& options, const std::string& comment);
// The same keys as JSON, key -> value.
nlohmann::ordered_json tuned_json(const AdaptOptions& options);

// How the finalists are chosen on the validation set:
//   kAll         crossings, then distance, over the whole set;
//   kEveryCourse first the number of courses on which the finalist is at
//                least as good as the library's best single entry there
//                (crossings, then distance: each entry alone walks the set
//                too), then as kAll. A controller that loses to one of its
//                own gaits on some ground is worse than none there.
enum class ChooseBy { kAll, kEveryCourse };
const char* to_string(ChooseBy rule);
// a at least as good as b on one course: more crossings, or as many and no less distance.
bool at_least_as_good(const CourseSummary& a, const CourseSummary& b);

struct TuneSettings {
  std::string library_file;
  std::string train, validation;  // FILE[#SET]
  int generations = 12;           // CMA-ES generations after generation 0
  int population = 12;            // candidates a generation (lambda, >= 5)
  int finalists = 4;              // best distinct candidates of the search that walk the validation set
  double sigma0 = 0.3;            // initial step, of the unit box
  ChooseBy choose_by = ChooseBy::kEveryCourse;
  std::uint64_t seed = 1;
  AdaptOptions start;             // candidate 0 of generation 0, and the baseline on validation
  std::string start_file;         // where `start` came from ("" = the built-in defaults)
  nlohmann::ordered_json world;   // the episodes' world flags, recorded (engine, robot, reality gap)
};

// A set's score: crossings first, then distance (lower is better).
double course_set_score(int crossed, double mean_distance);

struct TuneProgress {
  int generation = 0, generations = 0;
  double best_score = 0.0;
  int best_crossed = 0, episodes = 0;
  double best_mean_distance = 0.0;
};

// Runs (or resumes, when `dir` holds a search of the same settings) the
// search, then the validation; returns the summary that `quadevo adapt tune`
// prints (also DIR/finished.json). Throws InputError when `dir` holds
// another search or a damaged file.
nlohmann::ordered_json run_tune(const TuneSettings& settings, const std::filesystem::path& dir,
                                const std::function<World(const CourseEpisode&)>& make_world, int workers,
                                const std::function<void(const TuneProgress&)>& progress = {});

}  // namespace quadevo
