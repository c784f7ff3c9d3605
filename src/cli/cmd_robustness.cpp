// `quadevo robustness GENOME [--config FILE | --preset NAME] [--seeds N]`:
// the genome in its own world and in perturbed copies of it, the check
// before hardware (docs/deploy.md#robustness), with each case's gait measures
// (docs/model.md#gait-measures). Prints one JSON object, or a Markdown table
// with --markdown.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/world_options.hpp"
#include "config/world_flags.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "deploy/robustness.hpp"
#include "genome/expand.hpp"
#include "genome/json.hpp"

namespace quadevo::cli {

namespace {

struct RobustnessCliOptions {
  std::string genome_file;
  std::string config_file;
  std::string preset;
  std::string terrain;
  int seeds = 5;
  bool markdown = false;
  std::string cases;  // comma-separated names; empty: all
};

// The battery's cases named in `names` (comma-separated), nominal first
// always, since the shares are of its distance; in the battery's order.
std::vector<RobustnessCase> chosen_cases(std::vector<RobustnessCase> all, const std::string& names) {
  if (names.empty()) return all;
  std::vector<std::string> wanted;
  for (std::size_t at = 0; at <= names.size();) {
    const std::size_t comma = std::min(names.find(',', at), names.size());
    wanted.push_back(names.substr(at, comma - at));
    at = comma + 1;
  }
  std::string known;
  for (const RobustnessCase& c : all) known += (known.empty() ? "" : ", ") + c.name;
  for (const std::string& name : wanted)
    if (std::none_of(all.begin(), all.end(), [&](const RobustnessCase& c) { return c.name == name; }))
      throw_input_error("--cases", "", "comma-separated case names of this world's battery (" + known + ")",
                        name.empty() ? "an empty name" : name);
  std::vector<RobustnessCase> out;
  for (RobustnessCase& c : all)
    if (c.name == "nominal" || std::find(wanted.begin(), wanted.end(), c.name) != wanted.end()) out.push_back(std::move(c));
  return out;
}

constexpr double kMinNominalDistance = 0.1;  // m; below it, distance_of_nominal is null

}  // namespace

void add_robustness_command(CLI::App& app, int& status) {
  auto o = std::make_shared<RobustnessCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "robustness",
      "Walk a genome in its own world and in perturbed copies of it: tilt noise, contact errors, control delay,\n"
      "a heavier torso, weaker and slower servos, a DC-motor servo, slippery, rough and other rough ground, the other physics engine.\n"
      "Prints distance, tilt, falls and the gait measures per case as JSON (docs/deploy.md#robustness)");
  cmd->add_option("genome", o->genome_file, "Genome JSON file (e.g. DIR/best.json)")->required();
  auto* config_opt = cmd->add_option("--config", o->config_file, "Run configuration TOML (e.g. DIR/config.toml): the nominal world");
  cmd->add_option("--preset", o->preset, "Built-in configuration whose world is the nominal one")->excludes(config_opt);
  cmd->add_option("--terrain", o->terrain, "Nominal terrain instead of the config's");
  cmd->add_option("--seeds", o->seeds, "Episodes (noise seeds 1..N) of each noisy case")->capture_default_str();
  cmd->add_flag("--markdown", o->markdown, "Print a Markdown table instead of JSON");
  cmd->add_option("--cases", o->cases, "Only these cases, comma-separated (e.g. servo_curve,servo_lag_5hz); nominal always");
  cmd->callback([o, cmd, &status] {
    if (o->seeds < 1 || o->seeds > 1000) throw_input_error("--seeds", "", "an integer in 1..1000", std::to_string(o->seeds));
    WorldFlags flags;
    flags.config_file = o->config_file;
    flags.preset = o->preset;
    flags.terrain = given(cmd, "--terrain", o->terrain);
    const ResolvedWorld resolved = resolve_world(flags, "robustness");
    const World& w = resolved.world;
    const Network net = expand(load_genome_file(o->genome_file, resolved.limits));
    const auto results = run_robustness(net, chosen_cases(robustness_cases(w), o->cases), o->seeds);
    const RobustnessResult& nominal = results.front();
    // A share of a nominal distance near 0 says nothing.
    const bool share_ok = std::fabs(nominal.distance_mean) >= kMinNominalDistance;
    if (o->markdown) {
      std::cout << "| case | what differs | episodes | distance (m), mean / min | of nominal | tilt (deg) | falls | stride (Hz) | duty "
                   "factor | cost of transport | slip share |\n"
                   "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
      for (const auto& r : results) {
        const double percent = 100.0 * r.distance_mean / nominal.distance_mean;
        // Rounded, with no "-0 %" for a share just under zero.
        const std::string share = share_ok ? format_number("%.0f", std::fabs(percent) < 0.5 ? 0.0 : percent) + " %" : "-";
        std::cout << "| " << r.name << " | " << r.what << " | " << r.episodes << " | " << format_number("%.2f", r.distance_mean) << " / "
                  << format_number("%.2f", r.distance_min) << " | " << share << " | " << format_number("%.2f", r.tilt_mean) << " | " << r.falls << "/"
                  << r.episodes << (r.diverged ? " (" + std::to_string(r.diverged) + " diverged)" : "") << " | "
                  << format_number("%.2f", r.stride_hz) << " | " << format_number("%.2f", r.duty_factor) << " | "
                  << (std::isfinite(r.cost_of_transport) ? format_number("%.2f", r.cost_of_transport) : "-") << " | "
                  << format_number("%.2f", r.slip_share) << " |\n";
      }
    } else {
      nlohmann::ordered_json j;
      j["genome"] = o->genome_file;
      j["terrain"] = to_string(w.terrain);
      j["engine"] = to_string(w.episode.engine);
      j["seeds"] = o->seeds;
      auto cases = nlohmann::ordered_json::array();
      for (const auto& r : results) {
        nlohmann::ordered_json c;
        c["name"] = r.name;
        c["what"] = r.what;
        c["episodes"] = r.episodes;
        c["distance_mean"] = r.distance_mean;
        c["distance_min"] = r.distance_min;
        c["distance_of_nominal"] = share_ok ? nlohmann::ordered_json(r.distance_mean / nominal.distance_mean)
                                            : nlohmann::ordered_json(nullptr);
        c["tilt_mean"] = r.tilt_mean;
        c["fitness_mean"] = r.fitness_mean;
        c["falls"] = r.falls;
        c["diverged"] = r.diverged;
        // Means over the episodes (docs/model.md#gait-measures); cost of transport null without distance.
        c["gait"] = {{"stride_hz", r.stride_hz},
                     {"duty_factor", r.duty_factor},
                     {"cost_of_transport", std::isfinite(r.cost_of_transport) ? nlohmann::ordered_json(r.cost_of_transport)
                                                                                : nlohmann::ordered_json(nullptr)},
                     {"slip_share", r.slip_share}};
        cases.push_back(c);
      }
      j["cases"] = cases;
      std::cout << j.dump() << "\n";
    }
    status = 0;
  });
}

}  // namespace quadevo::cli
