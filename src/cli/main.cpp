// quadevo: evolve the sensory-motor interconnection of a quadruped's CPG.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/output_error.hpp"
#include "core/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "quadevo: evolves the sensory-motor interconnection of a neural oscillator (CPG)\n"
      "that makes a quadruped walk, with Bacterial Programming scored in ODE."};
  app.set_version_flag("--version", std::string("quadevo ") + quadevo::kVersion);
  app.require_subcommand(1);
  app.fallthrough(false);
  int status = 0;
  quadevo::cli::add_genome_command(app, status);
  quadevo::cli::add_cpg_command(app, status);
  quadevo::cli::add_simulate_command(app, status);
  quadevo::cli::add_evolve_command(app, status);
  quadevo::cli::add_config_command(app, status);
  quadevo::cli::add_report_command(app, status);
  quadevo::cli::add_replay_command(app, status);
  quadevo::cli::add_library_command(app, status);
  quadevo::cli::add_adapt_command(app, status);
  quadevo::cli::add_bench_command(app, status);
  quadevo::cli::add_export_command(app, status);
  quadevo::cli::add_robustness_command(app, status);
  quadevo::cli::add_study_command(app, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and the usage hint to stderr
    return 2;
  } catch (const quadevo::InputError& e) {
    std::cerr << "quadevo: error: " << e.what() << "\n";
    return 2;
  } catch (const quadevo::OutputError& e) {
    std::cerr << "quadevo: error: " << e.what() << "\n";
    return 3;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "quadevo: error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "quadevo: internal error: " << e.what() << "\n";
    return 1;
  }
  return status;
}
