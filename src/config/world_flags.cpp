#include "config/world_flags.hpp"

#include "core/error.hpp"
#include "core/files.hpp"
#include "genome/json.hpp"

namespace quadevo {

ResolvedWorld resolve_world(const WorldFlags& f, const std::string& command) {
  ResolvedWorld out;
  RunConfig c;
  if (!f.config_file.empty() && !f.preset.empty())
    throw_input_error("--preset", "", "either --config or --preset, not both", f.preset);
  if (f.config) {
    c = *f.config;
    out.source = !f.config_file.empty() ? f.config_file : !f.preset.empty() ? "preset " + f.preset : "the built-in defaults";
  } else if (!f.config_file.empty()) {
    c = load_config_file(f.config_file);
    out.source = f.config_file;
  } else if (!f.preset.empty()) {
    c = preset_config(f.preset);
    out.source = "preset " + f.preset;
  } else {
    resolve_robot_and_terrain(c, "defaults");
    out.source = "the built-in defaults";
  }
  out.limits = f.config_file.empty() ? file_limits() : c.limits;
  World& w = c.world;
  if (f.terrain) {
    w.terrain = parse_terrain(*f.terrain, "--terrain");
    c.terrain = *f.terrain;
  }
  if (f.robot_file) {
    w.robot = load_robot_file(*f.robot_file);
    c.robot_file = *f.robot_file;
    c.embedded_robot.reset();
  }
  if (f.seconds) {
    if (!(*f.seconds > 0.0 && *f.seconds <= 3600.0))
      throw_input_error("--seconds", "", "a number of seconds in (0, 3600]", format_double(*f.seconds));
    w.episode.seconds = *f.seconds;
  }
  if (f.seed) w.episode.seed = *f.seed;
  if (f.solver) w.episode.solver = parse_solver(*f.solver, "--solver");
  if (f.coupling) w.cpg.coupling = parse_coupling(*f.coupling, "--coupling");
  if (f.engine) w.episode.engine = parse_engine(*f.engine, "--engine");
  validate_world(w, command);
  out.world = w;
  out.config = std::move(c);
  return out;
}

}  // namespace quadevo
