#include "study/study.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "adapt/entry_episode.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/toml_fields.hpp"
#include "rundir/run_directory.hpp"

namespace quadevo {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStudyFile = "study.toml";
constexpr const char* kStudyMeta = "study.json";
constexpr const char* kRunsDir = "runs";

std::string string_of(const toml::table& t, const char* key, const std::string& file, const std::string& where) {
  const toml::node* n = t.get(key);
  if (!n) return "";
  if (!n->is_string()) throw_input_error(file, where + key, "a string", describe_toml_node(*n));
  return std::string(*n->value<std::string_view>());
}

std::vector<std::uint64_t> seeds_of(const toml::node& n, const std::string& file, const std::string& field) {
  const char* expected = "a non-empty array of distinct non-negative integers";
  if (!n.is_array() || n.as_array()->empty()) throw_input_error(file, field, expected, describe_toml_node(n));
  std::vector<std::uint64_t> seeds;
  for (const toml::node& e : *n.as_array()) {
    if (!e.is_integer() || *e.value<std::int64_t>() < 0) throw_input_error(file, field, expected, "an element " + describe_toml_node(e));
    const auto s = static_cast<std::uint64_t>(*e.value<std::int64_t>());
    for (std::uint64_t t : seeds)
      if (t == s) throw_input_error(file, field, expected, "seed " + std::to_string(s) + " twice");
    seeds.push_back(s);
  }
  return seeds;
}

// Put `value` at the dotted `path` of `out`, creating the tables on the way.
void put_path(toml::table& out, const std::string& path, const toml::node& value, const std::string& file,
              const std::string& field) {
  toml::table* t = &out;
  std::size_t at = 0;
  for (;;) {
    const std::size_t dot = path.find('.', at);
    const std::string part = path.substr(at, dot == std::string::npos ? std::string::npos : dot - at);
    if (part.empty()) throw_input_error(file, field, "a config key such as bp.individuals", "\"" + path + "\"");
    if (dot == std::string::npos) {
      if (t->contains(part)) throw_input_error(file, field, "each key once", "\"" + path + "\" twice");
      t->insert(part, value);
      return;
    }
    toml::node* next = t->get(part);
    if (!next) next = &t->insert(part, toml::table{}).first->second;
    if (!next->is_table()) throw_input_error(file, field, "a key of a section", "\"" + path + "\"");
    t = next->as_table();
    at = dot + 1;
  }
}

// The `set` table as a config file's table: nested tables and quoted dotted
// keys both name config keys; episode.terrain is the terrain's other name.
void flatten(const toml::table& in, const std::string& prefix, toml::table& out, const std::string& file,
             const std::string& field) {
  for (auto&& [k, node] : in) {
    std::string path = prefix + std::string(k.str());
    if (node.is_table()) {
      flatten(*node.as_table(), path + ".", out, file, field);
      continue;
    }
    if (path == "episode.terrain") path = "world.terrain";
    if (path == "seed" || path == "workers")
      throw_input_error(file, field + "." + path, "a config key other than seed and workers (the study's seeds and --workers set them)",
                        "\"" + path + "\"");
    put_path(out, path, node, file, field + "." + path);
  }
}

bool valid_name(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) return false;
  return s[0] != '.';
}

StudyGroup parse_group(const toml::table& g, int index, const std::vector<std::uint64_t>& default_seeds,
                       const std::string& file, const fs::path& base_dir) {
  const std::string where = "group[" + std::to_string(index) + "].";
  check_toml_keys(g, {"name", "description", "preset", "config", "seeds", "seed_from", "stage", "pool", "set"}, file,
                   where);
  StudyGroup out;
  out.name = string_of(g, "name", file, where);
  if (!valid_name(out.name))
    throw_input_error(file, where + "name", "a name of letters, digits, '-', '_' or '.' (it names the run directories)",
                      out.name.empty() ? "none" : "\"" + out.name + "\"");
  out.description = string_of(g, "description", file, where);
  out.preset = string_of(g, "preset", file, where);
  out.seed_from = string_of(g, "seed_from", file, where);
  out.config_file = string_of(g, "config", file, where);
  // A pool's name, or several: a group that is a step of more than one
  // protocol (the flat step two curricula share). Kept joined by ';'.
  if (const toml::node* p = g.get("pool")) {
    const char* expected = "a name of letters, digits, '-', '_' or '.', or a non-empty array of such names";
    std::vector<const toml::node*> names;
    if (p->is_array() && !p->as_array()->empty())
      for (const toml::node& e : *p->as_array()) names.push_back(&e);
    else if (p->is_string())
      names.push_back(p);
    else
      throw_input_error(file, where + "pool", p->is_array() ? expected : "a string or an array of strings",
                        describe_toml_node(*p));
    for (const toml::node* n : names) {
      const std::string name = n->is_string() ? std::string(*n->value<std::string_view>()) : "";
      if (!n->is_string() || !valid_name(name))
        throw_input_error(file, where + "pool", expected,
                          n->is_string() ? "\"" + name + "\"" : describe_toml_node(*n));
      out.pool += (out.pool.empty() ? "" : ";") + name;
    }
  }
  if (const toml::node* st = g.get("stage")) {
    if (!st->is_integer() || *st->value<std::int64_t>() < 0 || *st->value<std::int64_t>() > 100)
      throw_input_error(file, where + "stage", "an integer in [0, 100]", describe_toml_node(*st));
    out.stage = static_cast<int>(*st->value<std::int64_t>());
  }
  if (out.preset.empty() == out.config_file.empty())
    throw_input_error(file, where + "preset", "either preset = NAME or config = FILE",
                      out.preset.empty() ? "neither" : "both");
  if (const toml::node* s = g.get("seeds")) {
    out.seeds = seeds_of(*s, file, where + "seeds");
  } else {
    if (default_seeds.empty()) throw_input_error(file, where + "seeds", "seeds for the group (or a top-level seeds = [...])");
    out.seeds = default_seeds;
  }
  toml::table overrides;
  if (const toml::node* s = g.get("set")) {
    if (!s->is_table()) throw_input_error(file, where + "set", "a table of config keys", describe_toml_node(*s));
    flatten(*s->as_table(), "", overrides, file, where + "set");
  }
  // The file paths among the keys are relative to the study file's folder, as
  // `config` is, so that a study reads the same from any working directory.
  for (const auto& [section, key] :
       {std::pair{"world", "robot"}, {"bp", "seed_genome"}, {"bp", "structure"}, {"cmaes", "structure"}, {"adapt", "library"}}) {
    toml::table* t = overrides[section].as_table();
    toml::node* n = t ? t->get(key) : nullptr;
    if (!n || !n->is_string()) continue;  // absent, or a type apply_config_overrides names
    const std::string value(*n->value<std::string_view>());
    if (value.empty() || (std::string(key) == "structure" && value == "paper") || fs::path(value).is_absolute()) continue;
    t->insert_or_assign(key, (base_dir / value).lexically_normal().string());
  }
  RunConfig base;
  if (!out.preset.empty()) {
    try {
      base = preset_config(out.preset);
    } catch (const InputError& e) {
      throw InputError(file + ": " + where + "preset: " + e.what());
    }
  } else {
    fs::path p = out.config_file;
    if (p.is_relative()) p = base_dir / p;
    if (!fs::is_regular_file(p)) throw_input_error(file, where + "config", "a config file", "\"" + p.string() + "\" (not found)");
    base = load_config_file(p.string());
  }
  // (set.world = 3 is no table: apply_config_overrides names it)
  if (const toml::table* world = overrides["world"].as_table(); world && world->contains("robot")) base.embedded_robot.reset();
  apply_config_overrides(base, overrides, file + ": " + where + "set");
  if (!out.seed_from.empty() && !base.bp.seed_genome.empty())
    throw_input_error(file, where + "seed_from", "no set.bp.seed_genome beside it (seed_from chooses the seed genome)",
                      "both");
  if (!out.seed_from.empty() && base.bp.algorithm == "cmaes")
    throw_input_error(file, where + "seed_from", "a group whose bp.algorithm takes a seed genome (bacterial, ga, random)",
                      "bp.algorithm = \"cmaes\"");
  for (std::uint64_t seed : out.seeds) {
    RunConfig c = base;
    c.seed = seed;
    out.cells.push_back(std::move(c));
  }
  return out;
}

// The wall seconds a finished or partial run has used (its last generations.csv row).
double run_wall_seconds(const fs::path& dir) {
  const GenerationsCsv csv = read_generations_csv(RunDirectory(dir).generations());
  return csv.rows.empty() ? 0.0 : csv.rows.back().wall_seconds;
}

RunOutcome run_cells(const Study& study, const StudyOptions& options) {
  const std::vector<StudyCell> cells = study_cells(study, options.dir);
  fs::create_directories(options.dir / kRunsDir);
  StudyProgress progress;
  progress.runs = static_cast<int>(cells.size());
  int finished = 0;
  // The wall seconds of the finished runs, per group and over all: the estimate
  // of the time left. Counted before the first run: a study grown by groups
  // after a resume can have finished runs after unfinished ones.
  std::vector<std::vector<double>> group_walls(study.groups.size());
  std::vector<double> all_walls;
  std::vector<bool> run_done(cells.size());  // finished before or during this call
  const auto count_finished = [&](std::size_t i) {
    ++finished;
    run_done[i] = true;
    const double wall = run_wall_seconds(cells[i].dir);
    group_walls[static_cast<std::size_t>(cells[i].group)].push_back(wall);
    all_walls.push_back(wall);
  };
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (run_is_finished(cells[i].dir)) count_finished(i);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (run_done[i]) continue;  // only cell i's own run sets run_done[i] after the count above
    const StudyCell& cell = cells[i];
    const RunConfig& config = study.groups[static_cast<std::size_t>(cell.group)].cells[static_cast<std::size_t>(cell.seed_index)];
    progress.runs_done = finished;
    progress.current = cell.name;
    RunOptions run;
    run.dir = cell.dir;
    run.stop = options.stop;
    run.make_evaluator = options.make_evaluator;
    run.make_episode = [name = cell.name](const RunConfig& c) { return episode_factory(c, name); };
    run.on_generation = [&, i](const GenerationReport& r) {
      progress.generation = r;
      const double done = fraction_done(r);
      const double this_total = done > 0 ? r.wall_seconds / done : -1.0;
      if (r.generation <= 0 || this_total <= 0) {
        progress.seconds_left = -1.0;
      } else {
        double left = this_total - r.wall_seconds;
        for (std::size_t j = 0; j < cells.size(); ++j)
          if (j != i && !run_done[j])
            left += expected_run_seconds(group_walls[static_cast<std::size_t>(cells[j].group)], all_walls, this_total);
        progress.seconds_left = left;
      }
      if (options.on_progress) options.on_progress(progress);
    };
    RunOutcome outcome;
    if (is_run_directory(cell.dir)) {
      outcome = resume_run(run, options.workers);
    } else {
      RunConfig c = config;
      if (const std::string& from = study.groups[static_cast<std::size_t>(cell.group)].seed_from; !from.empty()) {
        const fs::path source = options.dir / kRunsDir / (from + "-s" + std::to_string(c.seed));
        if (!run_is_finished(source))  // parse_study orders the cells so that it ran before
          throw InputError(source.string() + ": expected the finished run that " + cell.name + " starts from (seed_from = \"" +
                           from + "\"), got " + (is_run_directory(source) ? "an unfinished run" : "none"));
        c.bp.seed_genome = RunDirectory(source).best().string();
      }
      if (options.workers > 0) c.workers = options.workers;
      else if (study.workers > 0) c.workers = study.workers;
      if (fs::exists(cell.dir)) fs::remove_all(cell.dir);  // killed before its config.toml was in place
      outcome = start_run(c, run);
    }
    if (outcome == RunOutcome::kInterrupted) return outcome;
    count_finished(i);
  }
  progress.runs_done = finished;
  progress.current.clear();
  progress.seconds_left = 0.0;
  if (options.on_progress) options.on_progress(progress);
  return RunOutcome::kFinished;
}

// The progress report of a run's last whole generation, from its files.
GenerationReport last_generation(const fs::path& dir, const RunConfig& config) {
  const GenerationsCsv csv = read_generations_csv(RunDirectory(dir).generations());
  GenerationReport r;
  r.generation = -1;
  r.generations = config.bp.generations;
  r.budget = config.bp.budget;
  for (const GenerationRow& row : csv.rows) {
    r.generation = row.generation;
    r.total_evaluations += row.evaluations;
    r.wall_seconds = row.wall_seconds;
  }
  return r;
}

}  // namespace

StudyStatus study_status(const fs::path& dir) {
  const Study study = load_study_directory(dir);
  StudyStatus status;
  status.name = study.name;
  const std::vector<StudyCell> cells = study_cells(study, dir);
  std::vector<std::vector<double>> group_walls(study.groups.size());
  std::vector<double> all_walls;
  std::vector<double> projected_total(cells.size(), -1.0);  // an unfinished run's pace so far, projected to its end
  double fallback = -1.0;  // the first such projection: the expectation when no run has finished
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const StudyCell& cell = cells[i];
    const StudyGroup& group = study.groups[static_cast<std::size_t>(cell.group)];
    StudyCellStatus c;
    c.name = cell.name;
    c.group = group.name;
    c.seed = group.seeds[static_cast<std::size_t>(cell.seed_index)];
    c.stage = group.stage;
    c.state = "not started";
    if (is_run_directory(cell.dir)) {
      const GenerationReport r = last_generation(cell.dir, group.cells[static_cast<std::size_t>(cell.seed_index)]);
      c.generation = r.generation;
      c.wall_seconds = r.wall_seconds;
      if (r.generation >= 0) c.progress = progress_text(r);
      if (run_is_finished(cell.dir)) {
        c.state = "finished";
        c.done = 1.0;
        ++status.finished;
        group_walls[static_cast<std::size_t>(cell.group)].push_back(r.wall_seconds);
        all_walls.push_back(r.wall_seconds);
      } else {
        c.state = "unfinished";
        c.done = r.generation >= 0 ? fraction_done(r) : 0.0;
        // As a running study projects its current run (generation 0 is too early to tell).
        if (r.generation > 0 && c.done > 0 && r.wall_seconds > 0) {
          projected_total[i] = r.wall_seconds / c.done;
          if (fallback < 0) fallback = projected_total[i];
        }
      }
    }
    status.cells.push_back(std::move(c));
  }
  bool known = true;
  double left = 0.0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const StudyCellStatus& c = status.cells[i];
    if (c.state == "finished") continue;
    const double total = projected_total[i] >= 0
                             ? projected_total[i]
                             : expected_run_seconds(group_walls[static_cast<std::size_t>(cells[i].group)], all_walls, fallback);
    if (total < 0) known = false;
    else left += std::max(0.0, total - c.wall_seconds);
  }
  status.seconds_left = known ? left : -1.0;
  return status;
}

nlohmann::json study_status_json(const StudyStatus& s, const std::string& dir) {
  nlohmann::json cells = nlohmann::json::array();
  for (const StudyCellStatus& c : s.cells)
    cells.push_back({{"name", c.name}, {"group", c.group}, {"seed", c.seed}, {"stage", c.stage}, {"state", c.state},
                     {"generation", c.generation}, {"progress", c.progress}, {"done", c.done},
                     {"wall_seconds", c.wall_seconds}});
  return {{"study", s.name}, {"dir", dir}, {"runs", s.cells.size()}, {"finished", s.finished},
          {"seconds_left", s.seconds_left < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.seconds_left)}, {"cells", cells}};
}

Study parse_study(const std::string& text, const std::string& file, const fs::path& base_dir) {
  const toml::table root = parse_toml(text, file);
  check_toml_keys(root, {"name", "description", "seeds", "workers", "battery", "group"}, file, "");
  Study study;
  study.name = string_of(root, "name", file, "");
  study.description = string_of(root, "description", file, "");
  std::vector<std::uint64_t> seeds;
  if (const toml::node* s = root.get("seeds")) seeds = seeds_of(*s, file, "seeds");
  if (const toml::node* w = root.get("workers")) {
    if (!w->is_integer() || *w->value<std::int64_t>() < 0 || *w->value<std::int64_t>() > 1024)
      throw_input_error(file, "workers", "an integer in [0, 1024]", describe_toml_node(*w));
    study.workers = static_cast<int>(*w->value<std::int64_t>());
  }
  if (const toml::node* b = root.get("battery")) {
    if (!b->is_boolean()) throw_input_error(file, "battery", "true or false", describe_toml_node(*b));
    study.battery = *b->value<bool>();
  }
  const toml::node* groups = root.get("group");
  if (!groups || !groups->is_array_of_tables() || groups->as_array()->empty())
    throw_input_error(file, "group", "at least one [[group]] table", groups ? describe_toml_node(*groups) : "none");
  int index = 0;
  std::set<std::string> names;
  for (const toml::node& g : *groups->as_array()) {
    StudyGroup group = parse_group(*g.as_table(), index, seeds, file, base_dir);
    if (!names.insert(group.name).second)
      throw_input_error(file, "group[" + std::to_string(index) + "].name", "a name no other group has", "\"" + group.name + "\" again");
    study.groups.push_back(std::move(group));
    ++index;
  }
  // A seed_from group names an earlier group that has each of its seeds no
  // later in its list, so that the run it starts from runs first (study_cells).
  for (std::size_t g = 0; g < study.groups.size(); ++g) {
    const StudyGroup& group = study.groups[g];
    if (group.seed_from.empty()) continue;
    const std::string field = "group[" + std::to_string(g) + "].seed_from";
    // Earlier: an earlier group of the same stage, or any group of an earlier stage.
    std::size_t source = 0;
    while (source < study.groups.size() && (source == g || study.groups[source].name != group.seed_from)) ++source;
    if (source == study.groups.size() || (source > g && study.groups[source].stage >= group.stage))
      throw_input_error(file, field, "the name of an earlier group", "\"" + group.seed_from + "\"");
    if (study.groups[source].stage > group.stage)
      throw_input_error(file, field, "a group of this stage or an earlier one (stage " + std::to_string(group.stage) + ")",
                        "\"" + group.seed_from + "\" of stage " + std::to_string(study.groups[source].stage));
    const bool earlier_stage = study.groups[source].stage < group.stage;
    const auto& from = study.groups[source].seeds;
    for (std::size_t i = 0; i < group.seeds.size(); ++i) {
      const auto at = std::find(from.begin(), from.end(), group.seeds[i]);
      if (at == from.end() || (!earlier_stage && static_cast<std::size_t>(at - from.begin()) > i))
        throw_input_error(file, field, "a group that runs seed " + std::to_string(group.seeds[i]) + " at or before position " +
                                           std::to_string(i + 1) + " of its seeds",
                          "\"" + group.seed_from + "\" " + (at == from.end() ? "without it" : "later"));
    }
  }
  return study;
}

Study load_study_file(const fs::path& path) {
  if (!fs::is_regular_file(path)) throw_input_error(path.string(), "", "a study file (docs/study.md)", "no such file");
  return parse_study(read_file(path), path.string(), path.parent_path());
}

std::vector<StudyCell> study_cells(const Study& study, const fs::path& dir) {
  std::vector<StudyCell> cells;
  std::size_t most = 0;
  std::set<int> stages;
  for (const auto& g : study.groups) {
    most = std::max(most, g.seeds.size());
    stages.insert(g.stage);
  }
  for (const int stage : stages) {
    for (std::size_t s = 0; s < most; ++s) {
      for (std::size_t g = 0; g < study.groups.size(); ++g) {
        const StudyGroup& group = study.groups[g];
        if (group.stage != stage || s >= group.seeds.size()) continue;
        StudyCell c;
        c.group = static_cast<int>(g);
        c.seed_index = static_cast<int>(s);
        c.name = group.name + "-s" + std::to_string(group.seeds[s]);
        c.dir = dir / kRunsDir / c.name;
        cells.push_back(std::move(c));
      }
    }
  }
  return cells;
}

bool is_study_directory(const fs::path& dir) {
  return fs::is_regular_file(dir / kStudyFile) && fs::is_regular_file(dir / kStudyMeta);
}

Study load_study_directory(const fs::path& dir) {
  if (!is_study_directory(dir))
    throw_input_error(dir.string(), "", "a study directory made by `quadevo study` (with study.toml and study.json)", "none");
  nlohmann::json meta;
  try {
    meta = nlohmann::json::parse(read_file(dir / kStudyMeta));
  } catch (const nlohmann::json::exception& e) {
    throw_input_error((dir / kStudyMeta).string(), "", "the study's JSON", e.what());
  }
  if (!meta.is_object() || meta.value("format", "") != "quadevo-study" || !meta.contains("base_dir") ||
      !meta["base_dir"].is_string())
    throw_input_error((dir / kStudyMeta).string(), "format", "{\"format\": \"quadevo-study\", \"base_dir\": ...}");
  fs::path base = meta["base_dir"].get<std::string>();
  if (base.is_relative()) base = dir / base;
  return parse_study(read_file(dir / kStudyFile), (dir / kStudyFile).string(), base);
}

RunOutcome start_study(const fs::path& study_file, const StudyOptions& options) {
  const Study study = load_study_file(study_file);
  const fs::path& dir = options.dir;
  if (fs::exists(dir)) {
    if (!fs::is_directory(dir)) throw_input_error(dir.string(), "", "a directory for the study", "a file");
    if (is_study_directory(dir))
      throw InputError(dir.string() + ": holds a study already; continue it with `quadevo study --resume " + dir.string() +
                       "` or choose a new --out directory");
    if (!fs::is_empty(dir))
      throw InputError(dir.string() + ": expected an empty or new directory for the study, got a non-empty directory");
  }
  fs::create_directories(dir);
  const fs::path base = fs::absolute(study_file).parent_path();
  const nlohmann::json meta{{"format", "quadevo-study"}, {"version", 1},
                            {"base_dir", fs::relative(base, fs::absolute(dir)).string()}};
  write_file_atomic(dir / kStudyFile, read_file(study_file));
  write_file_atomic(dir / kStudyMeta, meta.dump(1) + "\n");
  return run_cells(study, options);
}

RunOutcome resume_study(const StudyOptions& options) { return run_cells(load_study_directory(options.dir), options); }

namespace {

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

double expected_run_seconds(const std::vector<double>& group_walls, const std::vector<double>& all_walls, double fallback) {
  if (!group_walls.empty()) return median_of(group_walls);
  if (!all_walls.empty()) return median_of(all_walls);
  return fallback;
}

}  // namespace quadevo
