// Run configuration TOML, as `quadevo evolve --config` reads it.
#include "config/run_config.hpp"
#include "fuzz/fuzz_target.hpp"

void quadevo::fuzz::parse(const std::string& bytes) {
  const RunConfig c = parse_config(bytes, "fuzz.toml");
  quadevo::fuzz::must_parse_again([&] { (void)parse_config(config_to_toml(c), "again.toml"); });  // what it writes, it reads back
}
