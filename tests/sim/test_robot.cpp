#include <gtest/gtest.h>

#include <cmath>

#include "common/input_error.hpp"
#include "core/error.hpp"
#include "sim/robot.hpp"

using namespace quadevo;

namespace {

std::string error_of(const std::string& text) {
  return ::quadevo::test::input_error_of([&] { parse_robot_toml(text, "bad.toml"); });
}

}  // namespace

TEST(Robot, BuiltInDefaultEqualsShippedFile) {
  const Robot file = load_robot_file(std::string(QUADEVO_SOURCE_DIR) + "/robots/paper-quadruped.toml");
  EXPECT_EQ(file, default_robot()) << robot_to_toml(file);
}

// The DC-motor servo variant is the default robot with the MX-64's curve
// and a 5 Hz lag, and nothing else changed.
TEST(Robot, DcServoFileIsTheDefaultWithTheServoModel) {
  Robot file = load_robot_file(std::string(QUADEVO_SOURCE_DIR) + "/robots/paper-quadruped-dc-servo.toml");
  EXPECT_EQ(file.name, "paper-quadruped-dc-servo");
  EXPECT_EQ(file.servo.no_load_speed, 6.6);
  EXPECT_EQ(file.servo.bandwidth_hz, 5.0);
  file.name = default_robot().name;
  file.servo.no_load_speed = 0.0;
  file.servo.bandwidth_hz = 0.0;
  EXPECT_EQ(file, default_robot()) << robot_to_toml(file);
}

TEST(Robot, DefaultMatchesThePaper) {
  const Robot r = default_robot();
  EXPECT_NEAR(robot_mass(r), 6.0, 0.3);  // Section IV-B: 6 kg
  // Stance: ankle keeps the sole level, the foot is under the hip.
  EXPECT_DOUBLE_EQ(r.stance[kAnkle], r.stance[kKnee] - r.stance[kHipX]);
  const double foot_x = r.thigh_length * std::sin(r.stance[kHipX]) +
                        r.shank_length * std::sin(r.stance[kHipX] - r.stance[kKnee]);
  EXPECT_NEAR(foot_x, 0.0, 1e-12);
  const JointAngles s = stance_angles(r);
  for (const auto& leg : s) EXPECT_EQ(leg, r.stance);
}

TEST(Robot, TomlRoundTripIsExact) {
  Robot r = default_robot();
  r.name = "odd \"name\"";
  r.servo.kp = 0.1 + 0.2;  // not a short decimal
  r.contact.max_contacts = 3;
  r.limits[kKnee] = {-0.25, 2.5};
  EXPECT_EQ(parse_robot_toml(robot_to_toml(r), "round-trip"), r);
}

TEST(Robot, MissingKeysKeepDefaults) {
  const Robot r = parse_robot_toml("[servo]\nkp = 30\n", "partial.toml");
  Robot expected = default_robot();
  expected.servo.kp = 30.0;
  EXPECT_EQ(r, expected);
}

TEST(Robot, ServoCurveKeysAreCheckedAndOffByDefault) {
  EXPECT_EQ(default_robot().servo.no_load_speed, 0.0);
  EXPECT_EQ(default_robot().servo.bandwidth_hz, 0.0);
  const Robot r = parse_robot_toml("[servo]\nno_load_speed = 5.5\nbandwidth_hz = 8\n", "servo.toml");
  EXPECT_EQ(r.servo.no_load_speed, 5.5);
  EXPECT_EQ(r.servo.bandwidth_hz, 8.0);
  EXPECT_NE(error_of("[servo]\nno_load_speed = -1\n").find("bad.toml: servo.no_load_speed: expected 0 (off) or a speed"),
            std::string::npos);
  EXPECT_NE(error_of("[servo]\nbandwidth_hz = 5000\n").find("bad.toml: servo.bandwidth_hz: expected 0 (off) or a cut-off"),
            std::string::npos);
  // The DC motor: driving along the motion the limit falls linearly; braking keeps the stall torque.
  ServoModel s;
  s.max_torque = 6.0;
  s.no_load_speed = 4.0;
  EXPECT_DOUBLE_EQ(servo_torque_limit(s, 2.0, 3.0), 3.0);
  EXPECT_DOUBLE_EQ(servo_torque_limit(s, -3.0, -4.0), 1.5);
  EXPECT_DOUBLE_EQ(servo_torque_limit(s, 2.0, 1.0), 6.0) << "braking";
  EXPECT_DOUBLE_EQ(servo_torque_limit(s, 0.0, 3.0), 6.0) << "at rest";
  EXPECT_GT(servo_torque_limit(s, 5.0, 6.0), 0.0) << "beyond no-load speed: a millionth, never 0";
  s.no_load_speed = 0.0;
  EXPECT_EQ(servo_torque_limit(s, 5.0, 6.0), 6.0) << "off: the flat limit";
}

TEST(Robot, ErrorsNameFileAndField) {
  EXPECT_EQ(error_of("[servo]\nkp = -1.0\n"),
            "bad.toml: servo.kp: expected a positive number up to 10000 1/s (a plausible robot), got -1");
  EXPECT_EQ(error_of("[servo]\nkp = \"fast\"\n"), "bad.toml: servo.kp: expected a number, got the string \"fast\"");
  EXPECT_EQ(error_of("[servo]\nkpp = 1.0\n"), "bad.toml: servo.kpp: expected a known key of [servo] (kp, max_speed, max_torque, no_load_speed, bandwidth_hz; docs/robot.md), got an unknown key");
  EXPECT_EQ(error_of("[wheels]\nn = 4\n"), "bad.toml: wheels: expected a known section (contact, foot, hip, limits, servo, shank, stance, thigh, torso; "
            "docs/robot.md), got an unknown table");
  EXPECT_EQ(error_of("[torso]\nsize = [0.4, 0.2]\n"), "bad.toml: torso.size: expected an array of 3 numbers, got an array of 2");
  EXPECT_EQ(error_of("[torso]\nsize = [0.4, 0.2, \"x\"]\n"), "bad.toml: torso.size[2]: expected a number, got the string \"x\"");
  EXPECT_EQ(error_of("[limits]\nknee = [1.0, 0.5]\n"), "bad.toml: limits.knee: expected lo < hi, got 0.5");
  EXPECT_EQ(error_of("[stance]\nknee = 3.0\n"), "bad.toml: stance.knee: expected an angle within limits.knee, got 3");
  EXPECT_EQ(error_of("[contact]\nmax_contacts = 2.5\n"), "bad.toml: contact.max_contacts: expected an integer in [1, 16], got 2.5");
  EXPECT_EQ(error_of("servo = 3\n"), "bad.toml: servo: expected a table [servo], got 3");
  const std::string syntax = error_of("[servo\nkp = 1\n");
  EXPECT_EQ(syntax.rfind("bad.toml:1:", 0), 0u) << syntax;
}

// Absurd but well-formed values once aborted ODE (a 1e308 kg torso) or hung
// it (a 1e9 m hip offset); they are refused, naming the field.
TEST(Robot, ImplausibleValuesAreRefused) {
  EXPECT_EQ(error_of("[torso]\nmass = 1e308\n"),
            "bad.toml: torso.mass: expected a positive number up to 1000 kg (a plausible robot), got 1e+308");
  EXPECT_NE(error_of("[thigh]\nlength = 1e300\n").find("bad.toml: thigh.length: expected a positive number up to 10 m"),
            std::string::npos);
  EXPECT_NE(error_of("[hip]\noffset = [1e9, 0.1, -0.04]\n").find("bad.toml: hip.offset[0]: expected a finite number within"),
            std::string::npos);
  EXPECT_NE(error_of("[servo]\nmax_torque = 1e12\n").find("servo.max_torque"), std::string::npos);
  EXPECT_NE(error_of("[contact]\ndamping = 1e30\n").find("contact.damping"), std::string::npos);
}

TEST(Robot, MissingFileIsAnInputError) {
  EXPECT_THROW(load_robot_file("/nonexistent/robot.toml"), InputError);
}
