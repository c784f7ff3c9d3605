#include "rundir/run_directory.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "core/files.hpp"

namespace quadevo {

namespace fs = std::filesystem;

fs::path RunDirectory::history_file(int generation) const {
  char name[32];
  std::snprintf(name, sizeof name, "gen_%04d.json", generation);
  return history() / name;
}

std::map<int, fs::path> RunDirectory::history_files() const {
  std::map<int, fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(history(), ec)) return out;
  for (const auto& e : fs::directory_iterator(history(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() < 10 || name.rfind("gen_", 0) != 0 || e.path().extension() != ".json") continue;
    const std::string digits = name.substr(4, name.size() - 9);
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    out[std::stoi(digits)] = e.path();
  }
  return out;
}

bool RunDirectory::holds_run() const {
  std::error_code ec;
  return fs::is_regular_file(config(), ec);
}

bool RunDirectory::holds_any_run_file() const {
  std::error_code ec;
  return fs::is_regular_file(config(), ec) || fs::is_regular_file(generations(), ec) ||
         fs::is_regular_file(best(), ec) || fs::is_regular_file(checkpoint(), ec) || fs::is_regular_file(finished(), ec) ||
         fs::is_directory(history(), ec);
}

std::vector<EmbeddedFile> embedded_files(RunConfig& c) {
  std::vector<EmbeddedFile> out;
  if (c.bp.algorithm == "cmaes" && c.cmaes.structure != "paper")
    out.push_back({&c.cmaes.structure, &RunDirectory::cmaes_structure});
  if (!c.bp.structure.empty() && c.bp.structure != "paper") out.push_back({&c.bp.structure, &RunDirectory::bp_structure});
  if (!c.bp.seed_genome.empty()) out.push_back({&c.bp.seed_genome, &RunDirectory::seed_genome});
  if (!c.adapt.library.empty()) out.push_back({&c.adapt.library, &RunDirectory::adapt_library});
  return out;
}

RunConfig with_run_inputs(RunConfig config, const fs::path& dir) {
  for (const EmbeddedFile& f : embedded_files(config)) *f.value = (dir / *f.value).string();
  return config;
}

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::stringstream ss(s);
  while (std::getline(ss, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

bool parse_double(const std::string& s, double& out) {
  if (s == "nan" || s == "inf") {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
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

}  // namespace

GenerationsCsv read_generations_csv(const fs::path& path) {
  GenerationsCsv out;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    out.problem = "is missing";
    return out;
  }
  std::stringstream in(read_file(path));
  std::string line;
  if (!std::getline(in, line)) {
    out.problem = "is empty";
    return out;
  }
  const std::vector<std::string> header = split(line, ',');
  auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int c_gen = col("generation"), c_evals = col("evaluations"), c_best = col("best_fitness"),
            c_mean = col("mean_fitness"), c_worst = col("worst_fitness"), c_joints = col("best_joints"),
            c_npj = col("best_neurons_per_joint"), c_total = col("best_total_neurons"), c_dist = col("best_distance"),
            c_tilt = col("best_tilt"), c_wall = col("wall_seconds"), c_simulated = col("simulated"),
            c_fell = col("best_fell");
  if (c_gen < 0 || c_best < 0) {
    out.problem = "has no generation/best_fitness columns (header: " + line + ")";
    return out;
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line, ',');
    if (f.size() != header.size()) {
      ++out.unreadable_rows;
      continue;
    }
    auto get_d = [&](int c, double& dst) { return c < 0 || parse_double(f[static_cast<std::size_t>(c)], dst); };
    auto get_i = [&](int c, long long& dst) { return c < 0 || parse_int(f[static_cast<std::size_t>(c)], dst); };
    GenerationRow r;
    long long gen = 0, evals = 0, joints = 0, total = 0, simulated = -1;
    bool ok = get_i(c_gen, gen) && get_i(c_evals, evals) && get_i(c_simulated, simulated) && get_d(c_best, r.best) &&
              get_d(c_mean, r.mean) && get_d(c_worst, r.worst) && get_i(c_joints, joints) && get_i(c_total, total) &&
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
    if (ok && c_fell >= 0) {  // empty: not recorded
      const std::string& fell = f[static_cast<std::size_t>(c_fell)];
      if (fell == "0" || fell == "1") r.best_fell = fell == "1";
      else if (!fell.empty()) ok = false;
    }
    if (!ok) {
      ++out.unreadable_rows;
      continue;
    }
    r.generation = static_cast<int>(gen);
    r.evaluations = evals;
    r.simulated = simulated;
    r.joints = static_cast<int>(joints);
    r.total_neurons = static_cast<int>(total);
    out.rows.push_back(std::move(r));
  }
  return out;
}

}  // namespace quadevo
