// `quadevo adapt LIB.json --terrain COURSE [--seconds T] [--trace OUT.csv]
// [--html OUT.html]`: one episode of the adaptive controller, which switches
// between the library's genomes as its estimator reads the ground
// (docs/adaptive.md). Prints one JSON object; --html writes the 3D replay with
// the switches marked on its timeline. `--courses FILE[#SET]` instead walks
// every course and seed of a course set and prints one summary over them.
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adapt/course_run.hpp"
#include "adapt/course_set.hpp"
#include "adapt/course_set_run.hpp"
#include "adapt/library.hpp"
#include "adapt/timeline.hpp"
#include "bp/evaluator.hpp"
#include "cli/commands.hpp"
#include "config/run_config.hpp"
#include "config/world_flags.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "eval/fitness.hpp"
#include "eval/world.hpp"
#include "report/replay.hpp"
#include "tune/tune.hpp"

namespace quadevo::cli {

namespace {

struct AdaptCliOptions {
  std::string library_file;
  std::string terrain;
  std::string robot_file;
  double seconds = 60.0;
  std::uint64_t seed = 0;
  std::string solver;  // empty: the default of EpisodeSettings
  std::string engine;  // empty: the default of EpisodeSettings (ode)
  double sensor_noise_deg = 0.0, contact_error = 0.0;  // the reality gap (docs/deploy.md#robustness)
  int control_delay_samples = 0;
  std::string trace_file;
  std::string html_file;
  std::string viewer;
  std::string only;   // a label: that entry alone
  std::string start;  // a label: the entry at t = 0
  std::string adapt_config;  // a run config whose [adapt] estimator and switching keys replace the flags
  std::string courses;       // FILE[#SET]: a course set instead of --terrain
  int workers = 0;           // --courses: worker processes (0: one per core)
  AdaptOptions adapt;
  std::vector<CLI::Option*> tuning_given;  // the flags of the controller's settings on the command line
  std::string settings_from;               // where the settings came from (the output's "settings")
};

int entry_index(const ControllerLibrary& lib, const std::string& label, const std::string& flag,
                const std::string& file) {
  const int i = lib.find(label);
  if (i < 0) {
    std::string labels;
    for (const auto& e : lib.entries) labels += (labels.empty() ? "" : ", ") + e.label;
    throw_input_error(flag, "", "a label of " + file + " (" + labels + ")", "'" + label + "'");
  }
  return i;
}

// "single" (--only), "oracle" (--oracle) or "adaptive".
const char* mode_name(const AdaptCliOptions& o) {
  return o.adapt.fixed_entry >= 0 ? "single" : o.adapt.oracle ? "oracle" : "adaptive";
}

// Every estimator and switching parameter used.
nlohmann::ordered_json params_json(const AdaptCliOptions& o) {
  return controller_settings_json({o.adapt.estimator, o.adapt.switching});
}

nlohmann::ordered_json reality_gap_json(const World& w) {
  return {{"sensor_noise_deg", w.episode.sensor_noise_deg}, {"contact_error", w.episode.contact_error},
          {"control_delay_samples", w.episode.control_delay_samples}};
}

nlohmann::ordered_json result_json(const AdaptCliOptions& o, const World& w, const ControllerLibrary& lib,
                                   const AdaptResult& r, const std::vector<double>& baselines) {
  const auto label = [&](int i) { return lib.entries[static_cast<std::size_t>(i)].label; };
  nlohmann::ordered_json j;
  j["library"] = o.library_file;
  j["terrain"] = to_string(w.terrain);
  j["mode"] = mode_name(o);
  if (o.adapt.fixed_entry >= 0) j["only"] = label(o.adapt.fixed_entry);
  j["seconds"] = w.episode.seconds;
  j["seed"] = w.episode.seed;
  j["engine"] = to_string(w.episode.engine);
  j["solver"] = to_string(w.episode.solver);
  j["reality_gap"] = reality_gap_json(w);
  j["distance"] = r.episode.distance;
  j["tilt"] = r.episode.tilt;
  j["fell"] = r.episode.fell;
  j["fall_time"] = r.fall_time >= 0.0 ? nlohmann::ordered_json(r.fall_time) : nlohmann::ordered_json(nullptr);
  j["diverged"] = r.episode.diverged;
  j["samples"] = r.episode.samples;
  j["sim_seconds"] = r.episode.sim_seconds;
  j["fitness"] = r.episode.fitness;
  j["final_segment"] = r.final_segment;
  // The one crossing rule, as adapt.score = "crossed" scores it; null off a course.
  j["crossed"] = is_course(w.terrain) ? nlohmann::ordered_json(crossed_course(w.terrain, r.episode)) : nlohmann::ordered_json(nullptr);
  auto sw = nlohmann::ordered_json::array();
  for (const SwitchEvent& s : r.switches) {
    sw.push_back({{"time", s.time}, {"x", s.x}, {"from", label(s.from)}, {"to", label(s.to)}});
  }
  j["switches"] = sw;
  j["pitch_reflexes"] = r.pitch_reflexes;
  j["crest_timeouts"] = r.crest_timeouts;
  nlohmann::ordered_json est;
  est["accuracy"] = r.accuracy();
  est["settled_accuracy"] = r.settled_scored ? nlohmann::ordered_json(r.settled_accuracy()) : nlohmann::ordered_json(nullptr);
  est["settle_seconds"] = r.settle_seconds;
  est["samples"] = r.scored;
  est["settled_samples"] = r.settled_scored;
  nlohmann::ordered_json conf;
  for (int t = 0; t < kGroundClasses; ++t) {
    nlohmann::ordered_json row;
    for (int e = 0; e < kGroundClasses; ++e) {
      row[to_string(static_cast<GroundClass>(e))] = r.confusion[static_cast<std::size_t>(t)][static_cast<std::size_t>(e)];
    }
    conf[to_string(static_cast<GroundClass>(t))] = row;
  }
  est["confusion"] = conf;  // [true class][estimated class], samples
  auto seg = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.segment_seconds.size(); ++i) {
    nlohmann::ordered_json s;
    s["segment"] = i;
    s["ground"] = is_course(w.terrain) ? to_string(segment_terrain(w.terrain.course[i])) : to_string(w.terrain);
    s["seconds"] = r.segment_seconds[i];
    s["accuracy"] = r.segment_scored[i] ? nlohmann::ordered_json(static_cast<double>(r.segment_correct[i]) / r.segment_scored[i])
                                        : nlohmann::ordered_json(nullptr);
    seg.push_back(s);
  }
  est["per_segment"] = seg;
  j["estimator"] = est;
  nlohmann::ordered_json neurons;
  neurons["mean"] = r.mean_neurons;
  neurons["per_second"] = r.neurons_per_second;
  auto per_entry = nlohmann::ordered_json::array();
  for (const auto& e : lib.entries) per_entry.push_back({{"label", e.label}, {"neurons", 4 * e.genome.neurons_per_leg()}});
  neurons["entries"] = per_entry;
  j["active_neurons"] = neurons;
  auto cal = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < lib.entries.size(); ++i) {
    const auto th = rough_thresholds(o.adapt.estimator, baselines[i]);
    cal.push_back({{"label", lib.entries[i].label}, {"flat_roughness_deg", baselines[i]}, {"rough_enter_deg", th[0]},
                   {"rough_exit_deg", th[1]}});
  }
  j["estimator"]["calibration"] = cal;
  j["settings"] = o.settings_from;
  if (!o.adapt_config.empty()) j["adapt_config"] = o.adapt_config;
  j["params"] = params_json(o);
  return j;
}

// The replay page: the recorded episode, its timeline (controller, estimate,
// true ground, switches) and a summary with the table of switches.
void write_adapt_replay(const AdaptCliOptions& o, const World& w, const ControllerLibrary& lib, const AdaptRunner& runner,
                        const AdaptResult& r, const Trace& trace, const BodyTrajectory& bodies,
                        const report::ViewerAssets& assets) {
  using report::html_escape;
  const double end = bodies.times.empty() ? 0.0 : bodies.times.back();
  const std::string terrain = to_string(w.terrain);
  const std::string mode = o.adapt.fixed_entry >= 0 ? lib.entries[static_cast<std::size_t>(o.adapt.fixed_entry)].label + " alone"
                                                    : mode_name(o);
  std::string sum = std::string("distance ") + format_number("%.2f m", r.episode.distance) + ", tilt " +
                    format_number("%.2f deg", r.episode.tilt) + (r.episode.fell ? std::string(", fell at ") + format_number("%.2f s", r.fall_time) : "") +
                    ", " + std::to_string(r.switches.size()) + " switches, " + format_number("%.1f", r.mean_neurons) +
                    " active neurons on average, estimator " + format_number("%.0f %%", 100.0 * r.accuracy()) + " right";
  nlohmann::json info = {{"summary", mode + " on " + terrain + ": " + sum}};
  nlohmann::json data = report::replay_data(bodies, report::sample_terrain(runner.engine(), w.terrain, bodies), info);
  data["timeline"] = adapt_timeline(r, trace, lib, w.terrain, o.adapt.switching.blend_seconds, end);

  std::string h = "<p>" + html_escape(o.library_file) + " (" + html_escape(mode) + "), " +
                  html_escape(format_number("%.0f s", w.episode.seconds)) + ": " + html_escape(sum) + ".</p>\n";
  h += "<p>Under the slider: the library entry that drives the robot, the estimator's class and the ground really "
       "under the torso (for scoring only), with every switch marked; click a mark to jump to it.</p>\n";
  if (!r.switches.empty()) {
    h += "<table class=\"qe-switches\"><tr><th>#</th><th>time (s)</th><th>x (m)</th><th>from</th><th>to</th></tr>\n";
    for (std::size_t i = 0; i < r.switches.size(); ++i) {
      const SwitchEvent& s = r.switches[i];
      h += "<tr><td>" + std::to_string(i + 1) + "</td><td>" + format_number("%.2f", s.time) + "</td><td>" + format_number("%.2f", s.x) +
           "</td><td>" + html_escape(lib.entries[static_cast<std::size_t>(s.from)].label) + "</td><td>" +
           html_escape(lib.entries[static_cast<std::size_t>(s.to)].label) + "</td></tr>\n";
    }
    h += "</table>\n";
  }
  write_file_atomic(o.html_file, report::replay_page_html("quadevo adapt: " + mode + " on " + terrain, h, data, assets));
}

// The episode's world from the flags, on `terrain` with episode seed `seed`.
World adapt_world(const AdaptCliOptions& o, const std::string& terrain, std::uint64_t seed, double seconds) {
  WorldFlags flags;  // adapt's --seconds has its own default (60 s), so it is always given
  flags.terrain = terrain;
  if (!o.robot_file.empty()) flags.robot_file = o.robot_file;
  flags.seconds = seconds;
  flags.seed = seed;
  if (!o.solver.empty()) flags.solver = o.solver;
  if (!o.engine.empty()) flags.engine = o.engine;
  World w = resolve_world(flags, "adapt").world;
  w.episode.sensor_noise_deg = o.sensor_noise_deg;
  w.episode.contact_error = o.contact_error;
  w.episode.control_delay_samples = o.control_delay_samples;
  validate_world(w, "adapt");
  return w;
}

// The library, with the controller's settings and entries resolved from the flags.
ControllerLibrary load_adapt_setup(AdaptCliOptions& o) {
  ControllerLibrary lib = load_library_file(o.library_file);
  if (lib.entries.empty()) throw_input_error(o.library_file, "entries", "at least one entry (quadevo library add)", "none");
  if (!o.adapt_config.empty()) {
    // Every key is checked by the run config's reader (status 2 naming the file and key).
    const RunConfig c = load_config_file(o.adapt_config);
    check_removed_adapt_keys(c.adapt, o.adapt_config);
    o.adapt.estimator = c.adapt.estimator;
    o.adapt.switching = c.adapt.switching;
    o.settings_from = "--adapt-config";
  } else if (lib.controller) {
    // The library's settings, then each flag given on top (its value again).
    o.adapt.estimator = lib.controller->estimator;
    o.adapt.switching = lib.controller->switching;
    for (CLI::Option* opt : o.tuning_given) opt->run_callback();
    o.settings_from = o.tuning_given.empty() ? "library" : "library and flags";
  } else {
    o.settings_from = o.tuning_given.empty() ? "built-in" : "flags";
  }
  validate_estimator_params(o.adapt.estimator, "adapt");
  validate_switch_params(o.adapt.switching, "adapt");
  if (!o.only.empty()) o.adapt.fixed_entry = entry_index(lib, o.only, "--only", o.library_file);
  if (!o.start.empty()) o.adapt.start_entry = entry_index(lib, o.start, "--start", o.library_file);
  return lib;
}

// --courses: every episode of the set, one summary (docs/adaptive.md#course-sets).
void run_adapt_courses(AdaptCliOptions& o) {
  const CourseSet set = load_course_set(o.courses);
  const ControllerLibrary lib = load_adapt_setup(o);
  // Checked before any episode: the flags' world on the first course.
  const World first = adapt_world(o, set.episodes.front().terrain, set.episodes.front().seed, set.seconds);
  const auto make_world = [&o](const CourseEpisode& e) { return adapt_world(o, e.terrain, e.seed, e.seconds); };
  const int workers = o.workers > 0 ? o.workers : default_worker_count();
  const std::vector<CourseEpisodeScore> scores = run_course_set(set, lib, o.adapt, make_world, workers);
  nlohmann::ordered_json j;
  j["library"] = o.library_file;
  j["courses"] = set.file;
  j["set"] = set.name;
  j["mode"] = mode_name(o);
  if (o.adapt.fixed_entry >= 0) j["only"] = lib.entries[static_cast<std::size_t>(o.adapt.fixed_entry)].label;
  j["seconds"] = set.seconds;
  j["engine"] = to_string(first.episode.engine);
  j["solver"] = to_string(first.episode.solver);
  j["reality_gap"] = reality_gap_json(first);
  auto summary = nlohmann::ordered_json::array();
  for (const CourseSummary& c : summarize_course_set(set, scores)) {
    const auto terrain = [&]() -> nlohmann::ordered_json {
      for (const Course& course : set.courses)
        if (course.name == c.name) return course.terrain;
      return nullptr;
    };
    summary.push_back({{"course", c.name}, {"terrain", terrain()}, {"episodes", c.episodes}, {"crossed", c.crossed},
                       {"fell", c.fell}, {"mean_distance", c.mean_distance}, {"sd_distance", c.sd_distance},
                       {"mean_switches", c.mean_switches}, {"mean_accuracy", c.mean_accuracy}});
  }
  j["summary"] = summary;
  auto episodes = nlohmann::ordered_json::array();
  const std::vector<CourseEpisode>& eps = set.episodes;
  for (std::size_t i = 0; i < eps.size(); ++i) {
    const CourseEpisodeScore& s = scores[i];
    episodes.push_back({{"course", set.courses[static_cast<std::size_t>(eps[i].course)].name}, {"seed", eps[i].seed},
                        {"terrain", eps[i].terrain}, {"crossed", s.crossed}, {"fell", s.fell}, {"diverged", s.diverged},
                        {"distance", s.distance}, {"tilt", s.tilt}, {"fitness", s.fitness}, {"switches", s.switches},
                        {"accuracy", s.accuracy}, {"mean_neurons", s.mean_neurons}, {"samples", s.samples}});
  }
  j["episodes"] = episodes;
  j["settings"] = o.settings_from;
  if (!o.adapt_config.empty()) j["adapt_config"] = o.adapt_config;
  j["params"] = params_json(o);
  std::cout << j.dump() << "\n";
}

void run_adapt(AdaptCliOptions& o) {
  const ControllerLibrary lib = load_adapt_setup(o);
  World w = adapt_world(o, o.terrain, o.seed, o.seconds);
  // Before the episode: a missing viewer is an input error, not a lost run.
  report::ViewerAssets assets;
  if (!o.html_file.empty()) assets = report::load_viewer_assets(viewer_dir(o.viewer));
  AdaptRunner runner(w, lib, o.adapt);
  Trace trace;
  BodyTrajectory bodies;
  const bool want_trace = !o.trace_file.empty() || !o.html_file.empty();
  const AdaptResult r = runner.run(want_trace ? &trace : nullptr, o.html_file.empty() ? nullptr : &bodies);
  if (!o.trace_file.empty()) write_file_atomic(o.trace_file, trace.to_csv());
  if (!o.html_file.empty()) write_adapt_replay(o, w, lib, runner, r, trace, bodies, assets);
  auto j = result_json(o, w, lib, r, runner.rough_baselines());
  if (!o.html_file.empty()) j["html"] = o.html_file;
  std::cout << j.dump() << "\n";
}

struct TuneCliOptions {
  AdaptCliOptions world;  // library_file, robot_file, engine, solver, adapt_config; the reality gap
  TuneSettings settings;
  std::string out;
};

void run_adapt_tune(TuneCliOptions& t) {
  AdaptCliOptions& o = t.world;
  t.settings.library_file = o.library_file;
  const ControllerLibrary lib = load_adapt_setup(o);  // the library and --adapt-config, checked as adapt checks them
  t.settings.start = o.adapt;
  t.settings.start_file = !o.adapt_config.empty() ? o.adapt_config
                          : lib.controller        ? o.library_file + " (its controller settings)"
                                                  : "";
  t.settings.world = {{"engine", o.engine.empty() ? "default" : o.engine}, {"solver", o.solver.empty() ? "default" : o.solver},
                      {"robot", o.robot_file.empty() ? "built-in" : o.robot_file},
                      {"sensor_noise_deg", o.sensor_noise_deg}, {"contact_error", o.contact_error},
                      {"control_delay_samples", o.control_delay_samples}};
  const CourseSet train = load_course_set(t.settings.train);
  adapt_world(o, train.episodes.front().terrain, train.episodes.front().seed, train.seconds);  // the flags, checked
  const auto make_world = [&o](const CourseEpisode& e) {
    return adapt_world(o, e.terrain, e.seed, e.seconds);
  };
  const int workers = o.workers > 0 ? o.workers : default_worker_count();
  const auto j = run_tune(t.settings, t.out, make_world, workers, [](const TuneProgress& p) {
    std::fprintf(stderr, "adapt tune: generation %d/%d: best so far crosses %d of %d training episodes, mean %.2f m\n",
                 p.generation, p.generations, p.best_crossed, p.episodes, p.best_mean_distance);
  });
  std::cout << j.dump() << "\n";
}

// `quadevo adapt tune LIB.json --courses TRAIN --validate VALIDATION --out DIR`.
CLI::App* add_tune_command(CLI::App* adapt, int& status) {
  auto t = std::make_shared<TuneCliOptions>();
  CLI::App* cmd = adapt->add_subcommand(
      "tune",
      "Search the adaptive controller's estimator and switching settings with CMA-ES (pagmo) on a training course\n"
      "set, scored by crossings, then distance; walk the best candidates and the starting settings on a validation\n"
      "set and write the best there as DIR/adapt.toml (docs/adaptive.md#tuning-the-controller). The same command\n"
      "again resumes DIR to the same bytes");
  cmd->add_option("library", t->world.library_file, "Controller library JSON (quadevo library add)")->required();
  cmd->add_option("--courses", t->settings.train, "Training course set FILE[#SET], e.g. courses/train.toml")->required();
  cmd->add_option("--validate", t->settings.validation, "Validation course set FILE[#SET], e.g. courses/validation.toml")
      ->required();
  cmd->add_option("--out", t->out, "Search directory (created; the same command resumes it)")->required();
  cmd->add_option("--generations", t->settings.generations, "CMA-ES generations after generation 0")->capture_default_str();
  cmd->add_option("--population", t->settings.population, "Candidates a generation (CMA-ES's lambda, at least 5)")
      ->capture_default_str();
  cmd->add_option("--finalists", t->settings.finalists, "Best distinct candidates of the search that walk the validation set")
      ->capture_default_str();
  cmd->add_option("--sigma0", t->settings.sigma0, "CMA-ES's initial step, of the unit box")->capture_default_str();
  cmd->add_option_function<std::string>(
         "--choose-by",
         [t](const std::string& text) {
           if (text == "all") t->settings.choose_by = ChooseBy::kAll;
           else if (text == "every-course") t->settings.choose_by = ChooseBy::kEveryCourse;
           else throw_input_error("--choose-by", "", "every-course or all", "'" + text + "'");
         },
         "How the validation set chooses among the finalists: every-course (default: first the courses on which it is at "
         "least as good as the library's best single entry, each entry walking the set alone; then crossings, then "
         "distance) or all (crossings, then distance, over the whole set)")
      ->type_name("every-course|all");
  cmd->add_option("--seed", t->settings.seed, "Seed of the search's random streams")->capture_default_str();
  cmd->add_option("--workers", t->world.workers, "Worker processes (0 = one per core; the files do not depend on it)")
      ->capture_default_str();
  cmd->add_option("--adapt-config", t->world.adapt_config,
                  "Run config TOML whose [adapt] keys are the starting settings (candidate 0, and the baseline on "
                  "validation); default: the built-in defaults");
  cmd->add_option("--engine", t->world.engine, "Physics engine: ode (default, the paper's) or mujoco");
  cmd->add_option("--solver", t->world.solver, "ODE's solver: quickstep or dantzig (default: the built-in default)");
  cmd->add_option("--robot", t->world.robot_file, "Robot TOML file (default: the built-in paper quadruped)");
  cmd->callback([t, &status] {
    if (t->world.workers < 0) throw_input_error("--workers", "", "a worker count >= 0 (0: one per core)", std::to_string(t->world.workers));
    run_adapt_tune(*t);
    status = 0;
  });
  return cmd;
}

}  // namespace

void add_adapt_command(CLI::App& app, int& status) {
  auto o = std::make_shared<AdaptCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "adapt",
      "Walk a terrain (usually a course) with the adaptive controller: it estimates the ground from the robot's\n"
      "own sensors and switches between the library's genomes. Prints one JSON object: distance, tilt, fell,\n"
      "switches, estimator accuracy (scored against the true segment), active neurons (docs/adaptive.md)");
  cmd->add_option("library", o->library_file, "Controller library JSON (quadevo library add)");
  CLI::App* tune = add_tune_command(cmd, status);
  CLI::Option* terrain = cmd->add_option(
      "--terrain", o->terrain, "Terrain, e.g. course:flat(3m),rough(3m),slope:14(3m),flat(3m) or any quadevo simulate spec");
  CLI::Option* courses = cmd->add_option(
      "--courses", o->courses,
      "A course set FILE[#SET] (e.g. courses/validation.toml) instead of --terrain: one episode per course and seed, "
      "one summary (docs/adaptive.md#course-sets)");
  CLI::Option* workers = cmd->add_option("--workers", o->workers, "With --courses: worker processes (0 = one per core)")
                             ->capture_default_str();
  CLI::Option* seconds = cmd->add_option("--seconds", o->seconds, "Episode length (s)")->capture_default_str();
  CLI::Option* seed = cmd->add_option("--seed", o->seed, "Seed of the physics solver's randomness")->capture_default_str();
  cmd->add_option("--engine", o->engine, "Physics engine: ode (default, the paper's) or mujoco");
  cmd->add_option("--solver", o->solver, "ODE's solver: quickstep or dantzig (default: the built-in default)");
  cmd->add_option("--robot", o->robot_file, "Robot TOML file (default: the built-in paper quadruped)");
  cmd->add_option("--sensor-noise", o->sensor_noise_deg, "Reality gap: sigma of noise on the pitch and roll read (deg)")
      ->capture_default_str();
  cmd->add_option("--contact-error", o->contact_error, "Reality gap: chance a foot contact reading is flipped")
      ->capture_default_str();
  cmd->add_option("--delay", o->control_delay_samples, "Reality gap: control samples before the servos get the targets")
      ->capture_default_str();
  CLI::Option* trace = cmd->add_option("--trace", o->trace_file, "Write a per-sample CSV trace (columns: docs/adaptive.md)");
  CLI::Option* html = cmd->add_option("--html", o->html_file,
                  "Write a self-contained HTML page with the 3D replay, the switches marked on its timeline");
  cmd->add_option("--viewer", o->viewer, "Directory with replay.js and node_modules/three (default: the source tree's viewer/)");
  cmd->add_option("--only", o->only, "Use this library entry alone for the whole episode (the estimator still runs)");
  cmd->add_option("--start", o->start, "Entry at t = 0 (default: the library's flat entry)");
  CLI::Option* oracle = cmd->add_flag("--oracle", o->adapt.oracle,
                                      "The oracle baseline: choose entries on the true ground under the torso instead of the "
                                      "estimate (the estimator still runs and is scored)");
  cmd->add_option("--adapt-config", o->adapt_config,
                  "Run config TOML whose [adapt] estimator and switching keys set the controller (docs/config.md), "
                  "e.g. configs/adapt/slope-courses.toml; not with the flags that set them");
  const std::size_t first_tuning = cmd->get_options().size();
  EstimatorParams& e = o->adapt.estimator;
  SwitchParams& s = o->adapt.switching;
  cmd->add_option("--incline-window", e.incline_window_seconds, "Window of the mean ground incline (s)")
      ->capture_default_str();
  cmd->add_option("--rough-window", e.rough_window_seconds, "Window of the roughness (s)")->capture_default_str();
  cmd->add_option("--dwell", e.dwell_seconds, "Time a new class must hold before it is the estimate (s)")->capture_default_str();
  cmd->add_option("--rough-exit-dwell", e.rough_exit_dwell_seconds, "Time flat ground must hold to replace rough (s)")
      ->capture_default_str();
  cmd->add_option("--slope-from-rough-dwell", e.slope_from_rough_dwell_seconds,
                  "Time a slope must hold to replace rough (s)")
      ->capture_default_str();
  cmd->add_option("--slope-enter", e.slope_enter_deg, "Slope when |incline| rises to this (deg)")->capture_default_str();
  cmd->add_option("--slope-exit", e.slope_exit_deg, "Not a slope any more below this (deg)")->capture_default_str();
  cmd->add_option("--rough-enter-factor", e.rough_enter_factor, "Rough above this times the gait's flat-ground baseline")
      ->capture_default_str();
  cmd->add_option("--rough-exit-factor", e.rough_exit_factor, "Not rough any more below this times the baseline")
      ->capture_default_str();
  cmd->add_option("--blend", s.blend_seconds, "Joint-target cross-fade after a switch (s)")->capture_default_str();
  cmd->add_option("--hold", s.min_hold_seconds, "Minimum time between switches (s)")->capture_default_str();
  cmd->add_flag("--hold-steeper", s.hold_steeper_slope,
                "Keep the active slope entry while the estimate is a gentler slope (over a crest)");
  cmd->add_flag("--crest-to-gentler", s.crest_to_gentler_slope,
                "With --hold-steeper: leaving a slope, hand over to the next gentler slope entry, not the flat or rough one");
  cmd->add_option("--crest-hold", s.crest_hold_seconds,
                  "With --hold-steeper: the hold gives way after keeping a slope entry this long against an estimate that asks for a gentler one (s; 0 = never)")
      ->capture_default_str();
  cmd->add_option("--stand-before-steeper", s.stand_before_steeper_seconds,
                  "Hold the stance this long at a switch to a steeper slope entry, then fade into it (s; 0 = off)")
      ->capture_default_str();
  cmd->add_option("--stand-on-pitch", s.stand_on_pitch_deg,
                  "With --stand-before-steeper: on a flat or rough entry, a |pitch| beyond this starts the stance at once (deg; 0 = off)")
      ->capture_default_str();
  cmd->add_option("--stand-crouch", s.stand_crouch_rad,
                  "Every stance is the robot's flexed by this: hip_x and ankle + c, knee + 2c (rad; 0 = the robot's stance)")
      ->capture_default_str();
  cmd->add_option_function<std::string>(
         "--handover", [&s](const std::string& text) { s.handover = parse_handover(text, "--handover"); },
         "What the incoming entry's oscillator starts from at a switch: shared (the neurons both have; default), fresh "
         "(its initial state) or running (every entry runs all episode long)")
      ->type_name("shared|fresh|running");
  // The file or the flags, not both: which one wins would be a guess.
  const std::vector<CLI::Option*> all = cmd->get_options();
  const std::vector<CLI::Option*> tuning(all.begin() + static_cast<std::ptrdiff_t>(first_tuning), all.end());
  cmd->callback([o, tuning, terrain, courses, workers, seconds, seed, trace, html, tune, oracle, &status] {
    if (tune->parsed()) return;
    if (oracle->count() > 0 && !o->only.empty())
      throw_input_error("--oracle", "", "no --only beside it (a pinned entry never switches)", "--only " + o->only);
    if (o->library_file.empty()) throw_input_error("adapt", "LIB.json", "a controller library (quadevo adapt LIB.json --terrain T)");
    if ((terrain->count() > 0) == (courses->count() > 0))
      throw_input_error("--terrain", "", "exactly one of --terrain SPEC and --courses FILE[#SET]",
                        terrain->count() > 0 ? "both" : "neither");
    // A set fixes its seeds and length, and its summary has no single episode to trace.
    for (const CLI::Option* opt : {seconds, seed, trace, html})
      if (courses->count() > 0 && opt->count() > 0)
        throw_input_error("--courses", "", "no " + opt->get_name() + " beside it (the set gives its seeds and length)",
                          opt->get_name());
    if (courses->count() == 0 && workers->count() > 0)
      throw_input_error("--workers", "", "--courses beside it (one episode runs in this process)", "no --courses");
    if (o->workers < 0) throw_input_error("--workers", "", "a worker count >= 0 (0: one per core)", std::to_string(o->workers));
    for (CLI::Option* opt : tuning)
      if (opt->count() > 0) o->tuning_given.push_back(opt);
    if (!o->adapt_config.empty() && !o->tuning_given.empty())
      throw_input_error("--adapt-config", "", "no flag that sets the same keys beside it", o->tuning_given.front()->get_name());
    if (courses->count() > 0) run_adapt_courses(*o);
    else run_adapt(*o);
    status = 0;
  });
}

}  // namespace quadevo::cli
