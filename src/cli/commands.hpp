#pragma once
// One file per subcommand. Each add_*_command registers its options on `app`
// and a callback that fills a config struct, calls the library and stores the
// process exit status in `status`. Input errors are thrown as InputError and
// become exit status 2 in main().
#include <string>

#include <CLI/CLI.hpp>

namespace quadevo::cli {

void add_genome_command(CLI::App& app, int& status);
void add_cpg_command(CLI::App& app, int& status);
void add_simulate_command(CLI::App& app, int& status);
void add_evolve_command(CLI::App& app, int& status);
void add_config_command(CLI::App& app, int& status);
void add_report_command(CLI::App& app, int& status);
void add_replay_command(CLI::App& app, int& status);
void add_library_command(CLI::App& app, int& status);
void add_adapt_command(CLI::App& app, int& status);
void add_bench_command(CLI::App& app, int& status);
void add_export_command(CLI::App& app, int& status);
void add_robustness_command(CLI::App& app, int& status);
void add_study_command(CLI::App& app, int& status);

// Where three.js (node_modules/three) and replay.js are: the --viewer flag,
// else $QUADEVO_VIEWER_DIR, else the source tree's viewer/.
std::string viewer_dir(const std::string& flag);

}  // namespace quadevo::cli
