#include "report/run_data.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "config/run_config.hpp"
#include "core/error.hpp"
#include "core/files.hpp"

namespace quadevo::report {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

double number(const json& j) {
  if (j.is_number()) return j.get<double>();
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::stringstream ss(s);
  while (std::getline(ss, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}

bool parse_int(const std::string& s, long long& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtoll(s.c_str(), &end, 10);
  return end && *end == '\0';
}

// generations.csv by its header's column names; bad rows (e.g. a line cut by a kill) are skipped.
void read_generations(RunData& run) {
  const fs::path path = run.dir / "generations.csv";
  if (!fs::is_regular_file(path)) {
    run.missing.push_back("generations.csv is missing: no structure or fitness over generations (Fig. 6)");
    return;
  }
  std::stringstream in(read_file(path));
  std::string line;
  if (!std::getline(in, line)) {
    run.missing.push_back("generations.csv is empty: no structure or fitness over generations (Fig. 6)");
    return;
  }
  const std::vector<std::string> header = split(line, ',');
  auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int c_gen = col("generation"), c_evals = col("evaluations"), c_best = col("best_fitness"),
            c_mean = col("mean_fitness"), c_worst = col("worst_fitness"), c_joints = col("best_joints"),
            c_npj = col("best_neurons_per_joint"), c_total = col("best_total_neurons"), c_dist = col("best_distance"),
            c_tilt = col("best_tilt"), c_wall = col("wall_seconds"),
            c_simulated = col("simulated");
  if (c_gen < 0 || c_best < 0) {
    run.missing.push_back("generations.csv has no generation/best_fitness columns (header: " + line + ")");
    return;
  }
  int bad = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line, ',');
    if (f.size() != header.size()) {
      ++bad;
      continue;
    }
    GenerationRow r;
    long long iv = 0;
    double dv = 0.0;
    auto get_d = [&](int c, double& dst) {
      if (c < 0) return true;
      if (f[static_cast<std::size_t>(c)] == "nan" || f[static_cast<std::size_t>(c)] == "inf") {
        dst = std::numeric_limits<double>::quiet_NaN();
        return true;
      }
      if (!parse_double(f[static_cast<std::size_t>(c)], dv)) return false;
      dst = dv;
      return true;
    };
    auto get_i = [&](int c, long long& dst) {
      if (c < 0) return true;
      if (!parse_int(f[static_cast<std::size_t>(c)], iv)) return false;
      dst = iv;
      return true;
    };
    long long gen = 0, evals = 0, joints = 0, total = 0, simulated = -1;
    bool ok = get_i(c_gen, gen) && get_i(c_evals, evals) && get_i(c_simulated, simulated) && get_d(c_best, r.best) && get_d(c_mean, r.mean) &&
              get_d(c_worst, r.worst) && get_i(c_joints, joints) && get_i(c_total, total) &&
              get_d(c_dist, r.distance) && get_d(c_tilt, r.tilt) && get_d(c_wall, r.wall_seconds);
    if (ok && c_npj >= 0) {
      for (const std::string& part : split(f[static_cast<std::size_t>(c_npj)], ';')) {
        long long n = 0;
        if (!parse_int(part, n)) {
          ok = false;
          break;
        }
        r.neurons_per_joint.push_back(static_cast<int>(n));
      }
    }
    if (!ok) {
      ++bad;
      continue;
    }
    r.generation = static_cast<int>(gen);
    r.evaluations = evals;
    r.simulated = simulated;
    r.joints = static_cast<int>(joints);
    r.total_neurons = static_cast<int>(total);
    run.generations.push_back(std::move(r));
  }
  if (bad > 0) run.notes.push_back("generations.csv: skipped " + std::to_string(bad) + " unreadable line(s)");
  if (run.generations.empty()) run.missing.push_back("generations.csv has no complete generation yet");
}

void read_config(RunData& run) {
  const fs::path path = run.dir / "config.toml";
  if (!fs::is_regular_file(path)) {
    run.missing.push_back("config.toml is missing: the default configuration (Table II) is assumed");
    return;
  }
  try {
    run.config_text = read_file(path);
    run.config = load_config_file(path.string());
    run.has_config = true;
  } catch (const InputError& e) {
    run.config = RunConfig{};
    run.missing.push_back(std::string("config.toml is unreadable (") + e.what() +
                          "): the default configuration (Table II) is assumed");
  }
}

void read_checkpoint(RunData& run, std::optional<GenomeDocument>* best_from_population) {
  const fs::path path = run.dir / "checkpoint.json";
  if (!fs::is_regular_file(path)) {
    run.missing.push_back("checkpoint.json is missing: the run cannot be resumed, and evaluations/wall time come from generations.csv");
    return;
  }
  try {
    const json j = json::parse(read_file(path));
    if (j.value("format", "") != "quadevo-checkpoint") throw std::runtime_error("not a quadevo checkpoint");
    run.has_checkpoint = true;
    run.checkpoint_generation = j.value("generation", -1);
    run.total_evaluations = j.value("total_evaluations", std::int64_t{0});
    run.total_simulated = j.value("total_simulated", run.total_evaluations);
    run.wall_seconds = number(j.value("wall_seconds", json()));
    if (best_from_population && j.contains("population")) {
      double best = std::numeric_limits<double>::infinity();
      for (const json& b : j.at("population")) {
        const double f = number(b.at("result").at("fitness"));
        if (!(f < best)) continue;
        try {
          GenomeDocument d = genome_document_from_json(b.at("genome"), path.string(), run.config.limits);
          d.meta = json{{"result", b.at("result")}, {"generation", run.checkpoint_generation}};
          *best_from_population = std::move(d);
          best = f;
        } catch (const InputError&) {
        }
      }
    }
  } catch (const std::exception& e) {
    run.has_checkpoint = false;
    run.missing.push_back(std::string("checkpoint.json is unreadable (") + e.what() + ")");
  }
}

bool try_genome(RunData& run, const fs::path& rel) {
  try {
    GenomeDocument d = load_genome_document(run.dir / rel, run.config.limits);
    run.best = std::move(d);
    run.best_source = rel.string();
    return true;
  } catch (const InputError& e) {
    run.missing.push_back(rel.string() + " is unreadable: " + e.what());
    return false;
  }
}

}  // namespace

EpisodeResult result_from_meta(const json& j) {
  EpisodeResult r;
  r.fitness = number(j.value("fitness", json()));
  r.tilt = number(j.value("tilt", json()));
  r.remaining = number(j.value("remaining", json()));
  r.distance = number(j.value("distance", json()));
  r.fell = j.value("fell", false);
  r.diverged = j.value("diverged", false);
  r.samples = j.value("samples", 0);
  r.sim_seconds = number(j.value("sim_seconds", json()));
  return r;
}

RunData load_run(const fs::path& dir) {
  if (!fs::exists(dir)) throw_input_error(dir.string(), "", "a run directory made by `quadevo evolve`", "no such directory");
  if (!fs::is_directory(dir)) throw_input_error(dir.string(), "", "a run directory made by `quadevo evolve`", "a file");
  const bool any = fs::is_regular_file(dir / "config.toml") || fs::is_regular_file(dir / "generations.csv") ||
                   fs::is_regular_file(dir / "best.json") || fs::is_regular_file(dir / "checkpoint.json") ||
                   fs::is_directory(dir / "history");
  if (!any) {
    throw_input_error(dir.string(), "",
                      "a run directory made by `quadevo evolve` (config.toml, generations.csv, best.json, history/, "
                      "checkpoint.json)",
                      "a directory with none of them");
  }
  RunData run;
  run.dir = dir;
  read_config(run);
  read_generations(run);

  std::optional<GenomeDocument> from_population;
  read_checkpoint(run, &from_population);

  // The best genome: best.json, else the newest history file, else the checkpoint's population.
  std::vector<fs::path> history;
  if (fs::is_directory(dir / "history")) {
    for (const auto& e : fs::directory_iterator(dir / "history")) {
      const std::string name = e.path().filename().string();
      if (name.rfind("gen_", 0) == 0 && e.path().extension() == ".json") history.push_back(fs::path("history") / name);
    }
  }
  std::sort(history.begin(), history.end());
  run.history_files = static_cast<int>(history.size());
  if (history.empty()) run.missing.push_back("history/ has no gen_NNNN.json: the best of each generation is not kept");

  bool found = false;
  if (fs::is_regular_file(dir / "best.json")) {
    found = try_genome(run, "best.json");
  } else {
    run.missing.push_back("best.json is missing");
  }
  for (auto it = history.rbegin(); !found && it != history.rend(); ++it) {
    found = try_genome(run, *it);
    if (found) run.notes.push_back("the best genome is taken from " + it->string());
  }
  if (!found && from_population) {
    run.best = std::move(from_population);
    run.best_source = "checkpoint.json";
    run.notes.push_back("the best genome is taken from checkpoint.json's population");
    found = true;
  }
  if (!found) run.missing.push_back("no genome at all (best.json, history/, checkpoint.json): no gait figures, graphs or replay");
  if (found && run.best->meta.is_object()) {
    const json& m = run.best->meta;
    if (m.contains("result") && m.at("result").is_object()) run.best_result = result_from_meta(m.at("result"));
    if (m.contains("generation") && m.at("generation").is_number_integer()) run.best_generation = m.at("generation").get<int>();
    // Without config.toml, the genome's meta still says where it was evolved.
    if (!run.has_config && m.contains("terrain") && m.at("terrain").is_string()) {
      try {
        run.config.terrain = m.at("terrain").get<std::string>();
        resolve_robot_and_terrain(run.config, run.best_source + ": meta.terrain");
        run.notes.push_back("terrain '" + run.config.terrain + "' taken from " + run.best_source + " meta");
      } catch (const InputError&) {
        run.config.terrain = "flat";
        resolve_robot_and_terrain(run.config, "default");
      }
    }
    if (!run.has_config && m.contains("seed") && m.at("seed").is_number_unsigned()) {
      run.config.seed = m.at("seed").get<std::uint64_t>();
    }
  }

  if (!run.has_checkpoint) {
    for (const GenerationRow& r : run.generations) {
      run.total_evaluations += r.evaluations;
      run.total_simulated += r.simulated >= 0 ? r.simulated : r.evaluations;
    }
    if (!run.generations.empty()) run.wall_seconds = run.generations.back().wall_seconds;
  }
  const int done = run.generations.empty() ? 0 : run.generations.back().generation;
  if (run.has_config && !run.generations.empty() && done < run.config.bp.generations) {
    run.missing.push_back("the run stopped after generation " + std::to_string(done) + " of " +
                          std::to_string(run.config.bp.generations) + " (resume it with `quadevo evolve --resume " +
                          dir.string() + "`)");
  }
  return run;
}

}  // namespace quadevo::report
