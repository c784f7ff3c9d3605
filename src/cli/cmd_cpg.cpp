// `quadevo cpg FILE --seconds T [--csv OUT] [--config RUN.toml]`: run the
// expanded network open loop (all sensors 0) and print one row per 0.01 s
// control sample; --config reads the genome under that run's limits and
// integrates it with that run's oscillator constants.
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "cli/world_options.hpp"
#include "config/world_flags.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "cpg/oscillator.hpp"
#include "genome/expand.hpp"
#include "genome/json.hpp"

namespace quadevo::cli {

namespace {

struct CpgOptions {
  std::string genome_file;
  double seconds = 10.0;
  std::string csv;
  std::string coupling = "paper";
  std::string config_file;  // a run's config.toml: its genome limits and oscillator constants
};

std::string run_cpg_csv(const Network& net, const CpgParams& params, double seconds) {
  constexpr double kControlDt = 0.01;  // s, the paper's time sampling
  std::ostringstream out;
  out << "t";
  for (int i = 0; i < net.neuron_count(); ++i) out << "," << net.neuron_name(i) << ".y";
  for (int leg = 0; leg < kLegs; ++leg)
    for (int j = 0; j < net.evolved_joints; ++j)
      out << "," << leg_name(leg) << "." << phys_joint_name(kEvolvedToPhys[static_cast<std::size_t>(j)]);
  out << "\n";
  const long samples = std::lround(seconds / kControlDt);
  run_open_loop(net, params, samples, kControlDt, [&](long k, const OscillatorState& state, const JointSignals& theta) {
    out << format_double(static_cast<double>(k) * kControlDt);
    for (double y : state.y) out << "," << format_double(y);
    for (int leg = 0; leg < kLegs; ++leg)
      for (int j = 0; j < net.evolved_joints; ++j)
        out << "," << format_double(theta[static_cast<std::size_t>(leg)][static_cast<std::size_t>(j)]);
    out << "\n";
  });
  return out.str();
}

}  // namespace

void add_cpg_command(CLI::App& app, int& status) {
  auto opts = std::make_shared<CpgOptions>();
  CLI::App* cmd = app.add_subcommand(
      "cpg", "Integrate a genome's oscillator open loop (sensors 0) and print t, every neuron's y and every joint signal");
  cmd->add_option("genome", opts->genome_file, "Genome JSON file")->required();
  cmd->add_option("--seconds", opts->seconds, "Seconds to integrate (s)")->capture_default_str();
  cmd->add_option("--csv", opts->csv, "Write the CSV to this file instead of stdout");
  cmd->add_option("--coupling", opts->coupling, "J in eq. 1: paper (w*J) or inhibitory (w; J only in eq. 4)")
      ->capture_default_str();
  cmd->add_option("--config", opts->config_file,
                  "Run configuration TOML (e.g. DIR/config.toml): that run's genome limits, oscillator constants and coupling");
  cmd->callback([opts, cmd, &status] {
    if (!(opts->seconds > 0.0) || opts->seconds > 1.0e6)
      throw_input_error("--seconds", "", "a number of seconds in (0, 1e6]", std::to_string(opts->seconds));
    WorldFlags flags;
    flags.config_file = opts->config_file;
    flags.coupling = given(cmd, "--coupling", opts->coupling);
    const ResolvedWorld resolved = resolve_world(flags, "cpg");
    const Genome genome = load_genome_file(opts->genome_file, resolved.limits);
    const Network net = expand(genome);
    const CpgParams& params = resolved.world.cpg;
    const std::string csv = run_cpg_csv(net, params, opts->seconds);
    if (opts->csv.empty()) {
      std::cout << csv;
    } else {
      write_file_atomic(opts->csv, csv);
    }
    status = 0;
  });
}

}  // namespace quadevo::cli
