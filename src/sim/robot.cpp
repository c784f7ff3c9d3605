#include "sim/robot.hpp"

#include <cmath>
#include <sstream>

#include <toml++/toml.h>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/toml_fields.hpp"

namespace quadevo {

Robot default_robot() { return Robot{}; }

JointAngles stance_angles(const Robot& robot) {
  JointAngles a{};
  for (auto& leg : a) leg = robot.stance;
  return a;
}

double robot_mass(const Robot& r) {
  return r.torso_mass + kLegs * (r.thigh_mass + r.shank_mass + r.foot_mass);
}

namespace {

// Every key of the robot file (docs/robot.md), in one place: the reader and
// the writer both walk this list.
template <class V>
void visit_robot(Robot& r, V& v) {
  v.section("", "");
  v.string("name", r.name, "a name for reports");
  v.section("torso", "a box centred on the body frame");
  v.numbers("size", r.torso_size.data(), 3, "m (x, y, z)");
  v.number("mass", r.torso_mass, "kg");
  v.section("hip", "the front-left hip pivot");
  v.numbers("offset", r.hip_offset.data(), 3, "m, in the body frame");
  v.section("thigh", "a capsule, hip pivot to knee pivot");
  v.number("length", r.thigh_length, "m");
  v.number("radius", r.thigh_radius, "m");
  v.number("mass", r.thigh_mass, "kg");
  v.section("shank", "a capsule, knee pivot to ankle pivot");
  v.number("length", r.shank_length, "m");
  v.number("radius", r.shank_radius, "m");
  v.number("mass", r.shank_mass, "kg");
  v.section("foot", "a box at an offset from the ankle pivot");
  v.numbers("size", r.foot_size.data(), 3, "m");
  v.numbers("offset", r.foot_offset.data(), 3, "m");
  v.number("mass", r.foot_mass, "kg");
  v.section("limits", "[lo, hi] per physical joint, rad, leg-local");
  for (int j = 0; j < kJointsPerLeg; ++j) {
    JointLimit& lim = r.limits[static_cast<std::size_t>(j)];
    std::array<double, 2> lo_hi{lim.lo, lim.hi};
    v.numbers(phys_joint_name(j), lo_hi.data(), 2, "rad");
    lim = {lo_hi[0], lo_hi[1]};
  }
  v.section("stance", "the standing angle per physical joint, rad");
  for (int j = 0; j < kJointsPerLeg; ++j) v.number(phys_joint_name(j), r.stance[static_cast<std::size_t>(j)], "rad");
  v.section("servo", "position servos");
  v.number("kp", r.servo.kp, "1/s");
  v.number("max_speed", r.servo.max_speed, "rad/s");
  v.number("max_torque", r.servo.max_torque, "N*m");
  v.number("no_load_speed", r.servo.no_load_speed, "rad/s; the torque limit falls linearly from max_torque at rest to 0 here; 0 = flat");
  v.number("bandwidth_hz", r.servo.bandwidth_hz, "Hz; first-order lag of the commanded angle; 0 = none");
  v.section("contact", "foot-ground contact");
  v.number("stiffness", r.contact.stiffness, "N/m");
  v.number("damping", r.contact.damping, "N*s/m");
  v.integer("max_contacts", r.contact.max_contacts, 1, 16, "contact points per foot");
}

void check(bool ok, const std::string& where, const std::string& field, const std::string& expected,
           double got) {
  if (!ok) throw_input_error(where, field, expected, format_double(got));
}

}  // namespace

// Plausible bounds: far beyond any legged robot, but small enough that the
// engines' arithmetic stays finite (a 1e308 kg torso aborted ODE, a 1e9 m hip
// offset hung it; docs/robot.md#every-value-of-the-robot-file).
constexpr double kMaxLength = 10.0;     // m, any size, length or offset
constexpr double kMaxMass = 1000.0;     // kg, any one body
constexpr double kMaxGain = 1e4;        // 1/s, servo.kp
constexpr double kMaxSpeed = 1000.0;    // rad/s, servo.max_speed
constexpr double kMaxTorque = 1e5;      // N*m, servo.max_torque
constexpr double kMaxStiffness = 1e9;   // N/m, contact.stiffness
constexpr double kMaxDamping = 1e7;     // N*s/m, contact.damping

void validate_robot(const Robot& r, const std::string& where) {
  auto upto = [&](double v, double hi, const std::string& f, const char* unit) {
    check(std::isfinite(v) && v > 0.0 && v <= hi, where, f,
          "a positive number up to " + format_double(hi) + " " + unit + " (a plausible robot)", v);
  };
  auto offset = [&](double v, const std::string& f) {
    check(std::isfinite(v) && std::fabs(v) <= kMaxLength, where, f,
          "a finite number within +-" + format_double(kMaxLength) + " m (a plausible robot)", v);
  };
  for (int i = 0; i < 3; ++i) {
    upto(r.torso_size[static_cast<std::size_t>(i)], kMaxLength, "torso.size[" + std::to_string(i) + "]", "m");
    upto(r.foot_size[static_cast<std::size_t>(i)], kMaxLength, "foot.size[" + std::to_string(i) + "]", "m");
    offset(r.hip_offset[static_cast<std::size_t>(i)], "hip.offset[" + std::to_string(i) + "]");
    offset(r.foot_offset[static_cast<std::size_t>(i)], "foot.offset[" + std::to_string(i) + "]");
  }
  check(r.hip_offset[0] > 0.0 && r.hip_offset[1] > 0.0, where, "hip.offset",
        "the front-left hip: x > 0 and y > 0", r.hip_offset[0] > 0.0 ? r.hip_offset[1] : r.hip_offset[0]);
  upto(r.torso_mass, kMaxMass, "torso.mass", "kg");
  upto(r.thigh_length, kMaxLength, "thigh.length", "m");
  upto(r.thigh_radius, kMaxLength, "thigh.radius", "m");
  upto(r.thigh_mass, kMaxMass, "thigh.mass", "kg");
  upto(r.shank_length, kMaxLength, "shank.length", "m");
  upto(r.shank_radius, kMaxLength, "shank.radius", "m");
  upto(r.shank_mass, kMaxMass, "shank.mass", "kg");
  upto(r.foot_mass, kMaxMass, "foot.mass", "kg");
  check(2.0 * r.thigh_radius < r.thigh_length, where, "thigh.radius", "less than thigh.length / 2", r.thigh_radius);
  check(2.0 * r.shank_radius < r.shank_length, where, "shank.radius", "less than shank.length / 2", r.shank_radius);
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const auto& lim = r.limits[static_cast<std::size_t>(j)];
    const std::string name = phys_joint_name(j);
    check(std::isfinite(lim.lo), where, "limits." + name + "[0]", "a finite number", lim.lo);
    check(std::isfinite(lim.hi), where, "limits." + name + "[1]", "a finite number", lim.hi);
    check(lim.lo < lim.hi, where, "limits." + name, "lo < hi", lim.hi);
    check(lim.lo >= -3.0 && lim.hi <= 3.0, where, "limits." + name, "limits within -3..3 rad",
          lim.lo < -3.0 ? lim.lo : lim.hi);
    const double s = r.stance[static_cast<std::size_t>(j)];
    check(std::isfinite(s) && s >= lim.lo && s <= lim.hi, where, "stance." + name,
          "an angle within limits." + name, s);
  }
  upto(r.servo.kp, kMaxGain, "servo.kp", "1/s");
  upto(r.servo.max_speed, kMaxSpeed, "servo.max_speed", "rad/s");
  upto(r.servo.max_torque, kMaxTorque, "servo.max_torque", "N*m");
  check(std::isfinite(r.servo.no_load_speed) && r.servo.no_load_speed >= 0.0 && r.servo.no_load_speed <= kMaxSpeed, where,
        "servo.no_load_speed", "0 (off) or a speed up to " + format_double(kMaxSpeed) + " rad/s", r.servo.no_load_speed);
  check(std::isfinite(r.servo.bandwidth_hz) && r.servo.bandwidth_hz >= 0.0 && r.servo.bandwidth_hz <= 1000.0, where,
        "servo.bandwidth_hz", "0 (off) or a cut-off up to 1000 Hz", r.servo.bandwidth_hz);
  upto(r.contact.stiffness, kMaxStiffness, "contact.stiffness", "N/m");
  check(std::isfinite(r.contact.damping) && r.contact.damping >= 0.0 && r.contact.damping <= kMaxDamping, where,
        "contact.damping", "a non-negative number up to " + format_double(kMaxDamping) + " N*s/m", r.contact.damping);
  check(r.contact.max_contacts >= 1 && r.contact.max_contacts <= 16, where, "contact.max_contacts",
        "an integer in 1..16", r.contact.max_contacts);
}

Robot parse_robot_toml(const std::string& text, const std::string& where) {
  const toml::table root = parse_toml(text, where);
  Robot r = default_robot();
  TomlFieldReader reader(root, where, "docs/robot.md");
  visit_robot(r, reader);
  reader.finish();
  validate_robot(r, where);
  return r;
}

Robot load_robot_file(const std::filesystem::path& path) {
  return parse_robot_toml(read_file(path), path.string());
}

std::string robot_to_toml(const Robot& robot) {
  Robot copy = robot;
  TomlFieldWriter writer(false);
  visit_robot(copy, writer);
  return writer.str();
}

}  // namespace quadevo
