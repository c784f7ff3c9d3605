// `quadevo config (--preset NAME | --config FILE)`: print the resolved
// configuration, every key with its default and range, as a starting point.
#include <iostream>
#include <memory>
#include <string>

#include "config/run_config.hpp"
#include "cli/commands.hpp"

namespace quadevo::cli {

void add_config_command(CLI::App& app, int& status) {
  struct Options {
    std::string preset, file;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("config", "Print a resolved run configuration (TOML) to start from");
  auto* p = cmd->add_option("--preset", o->preset, "Preset name (default: Table II on flat ground)");
  cmd->add_option("--config", o->file, "Check and print this configuration file")->excludes(p);
  cmd->callback([o, &status] {
    RunConfig c;
    if (!o->preset.empty()) {
      c = preset_config(o->preset);
    } else if (!o->file.empty()) {
      c = load_config_file(o->file);
    } else {
      resolve_robot_and_terrain(c, "defaults");
    }
    std::cout << config_to_toml(c);
    status = 0;
  });
}

}  // namespace quadevo::cli
