// Robot TOML, as `quadevo simulate --robot` reads it.
#include "fuzz/fuzz_target.hpp"
#include "sim/robot.hpp"

void quadevo::fuzz::parse(const std::string& bytes) {
  const Robot r = parse_robot_toml(bytes, "fuzz.toml");
  quadevo::fuzz::must_parse_again([&] { (void)parse_robot_toml(robot_to_toml(r), "again.toml"); });  // what it writes, it reads back
}
