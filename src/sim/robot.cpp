#include "sim/robot.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/toml_text.hpp"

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

std::string text_of(const toml::node& n) {
  std::ostringstream ss;
  if (n.is_string()) {
    ss << '"' << n.as_string()->get() << '"';
  } else if (n.is_table()) {
    ss << "a table";
  } else if (n.is_array()) {
    ss << "an array of " << n.as_array()->size();
  } else if (n.is_integer()) {
    ss << n.as_integer()->get();
  } else if (n.is_floating_point()) {
    ss << n.as_floating_point()->get();
  } else if (n.is_boolean()) {
    ss << (n.as_boolean()->get() ? "true" : "false");
  } else {
    ss << "a date or time";
  }
  return ss.str();
}

// A TOML number as a double. Not node::value<double>(): it is empty for an
// integer that no double holds exactly (4444444444444444440, found by fuzz_robot).
double as_double(const toml::node& n) {
  return n.is_floating_point() ? n.as_floating_point()->get() : static_cast<double>(n.as_integer()->get());
}

// Reads one table of the file, remembering which keys were used so that
// unknown (misspelt) keys can be reported.
class TableReader {
 public:
  TableReader(const toml::table* table, std::string where, std::string prefix)
      : table_(table), where_(std::move(where)), prefix_(std::move(prefix)) {}

  void number(const char* key, double& out) {
    const toml::node* n = find(key);
    if (!n) return;
    if (!n->is_number()) throw_input_error(where_, field(key), "a number", text_of(*n));
    out = as_double(*n);
  }
  void integer(const char* key, int& out) {
    const toml::node* n = find(key);
    if (!n) return;
    if (!n->is_integer()) throw_input_error(where_, field(key), "an integer", text_of(*n));
    const auto v = n->value<std::int64_t>().value();
    if (v < -1000000 || v > 1000000) throw_input_error(where_, field(key), "an integer in -1e6..1e6", text_of(*n));
    out = static_cast<int>(v);
  }
  void string(const char* key, std::string& out) {
    const toml::node* n = find(key);
    if (!n) return;
    if (!n->is_string()) throw_input_error(where_, field(key), "a string", text_of(*n));
    out = n->as_string()->get();
  }
  template <std::size_t N>
  void numbers(const char* key, std::array<double, N>& out) {
    const toml::node* n = find(key);
    if (!n) return;
    const toml::array* a = n->as_array();
    if (!a || a->size() != N) {
      throw_input_error(where_, field(key), "an array of " + std::to_string(N) + " numbers", text_of(*n));
    }
    for (std::size_t i = 0; i < N; ++i) {
      const toml::node& e = *a->get(i);
      if (!e.is_number()) {
        throw_input_error(where_, field(key) + "[" + std::to_string(i) + "]", "a number", text_of(e));
      }
      out[i] = as_double(e);
    }
  }
  void limit(const char* key, JointLimit& out) {
    std::array<double, 2> v{out.lo, out.hi};
    numbers(key, v);
    out = {v[0], v[1]};
  }
  void reject_unknown() const {
    if (!table_) return;
    for (const auto& [k, v] : *table_) {
      if (!used_.count(std::string(k.str()))) {
        throw_input_error(where_, field(std::string(k.str()).c_str()), "a known key (docs/robot.md)",
                          "unknown key");
      }
    }
  }

 private:
  const toml::node* find(const char* key) {
    used_.insert(key);
    return table_ ? table_->get(key) : nullptr;
  }
  std::string field(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

  const toml::table* table_;
  std::string where_;
  std::string prefix_;
  std::set<std::string> used_;
};

const toml::table* sub_table(const toml::table& root, const char* key, const std::string& where) {
  const toml::node* n = root.get(key);
  if (!n) return nullptr;
  if (!n->is_table()) throw_input_error(where, key, "a table", text_of(*n));
  return n->as_table();
}

void check(bool ok, const std::string& where, const std::string& field, const std::string& expected,
           double got) {
  if (!ok) throw_input_error(where, field, expected, format_double(got));
}

std::string toml_double(double v) {
  std::string s = format_double(v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}

std::string toml_vec(const double* v, std::size_t n) {
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + toml_double(v[i]);
  return s + "]";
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
  upto(r.contact.stiffness, kMaxStiffness, "contact.stiffness", "N/m");
  check(std::isfinite(r.contact.damping) && r.contact.damping >= 0.0 && r.contact.damping <= kMaxDamping, where,
        "contact.damping", "a non-negative number up to " + format_double(kMaxDamping) + " N*s/m", r.contact.damping);
  check(r.contact.max_contacts >= 1 && r.contact.max_contacts <= 16, where, "contact.max_contacts",
        "an integer in 1..16", r.contact.max_contacts);
}

Robot parse_robot_toml(const std::string& text, const std::string& where) {
  toml::table root;
  try {
    root = toml::parse(text, where);
  } catch (const toml::parse_error& e) {
    std::ostringstream ss;
    ss << where << ":" << e.source().begin.line << ":" << e.source().begin.column << ": expected valid TOML: " << e.description();
    throw InputError(ss.str());
  }
  Robot r = default_robot();
  TableReader top(&root, where, "");
  top.string("name", r.name);
  static const char* kSections[] = {"torso", "hip", "thigh", "shank", "foot", "limits", "stance", "servo", "contact"};
  std::set<std::string> sections(std::begin(kSections), std::end(kSections));
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (key == "name") continue;
    if (!sections.count(key)) throw_input_error(where, key, "a known key (docs/robot.md)", "unknown key");
  }

  {
    TableReader t(sub_table(root, "torso", where), where, "torso");
    t.numbers("size", r.torso_size);
    t.number("mass", r.torso_mass);
    t.reject_unknown();
  }
  {
    TableReader t(sub_table(root, "hip", where), where, "hip");
    t.numbers("offset", r.hip_offset);
    t.reject_unknown();
  }
  {
    TableReader t(sub_table(root, "thigh", where), where, "thigh");
    t.number("length", r.thigh_length);
    t.number("radius", r.thigh_radius);
    t.number("mass", r.thigh_mass);
    t.reject_unknown();
  }
  {
    TableReader t(sub_table(root, "shank", where), where, "shank");
    t.number("length", r.shank_length);
    t.number("radius", r.shank_radius);
    t.number("mass", r.shank_mass);
    t.reject_unknown();
  }
  {
    TableReader t(sub_table(root, "foot", where), where, "foot");
    t.numbers("size", r.foot_size);
    t.numbers("offset", r.foot_offset);
    t.number("mass", r.foot_mass);
    t.reject_unknown();
  }
  {
    TableReader t(sub_table(root, "limits", where), where, "limits");
    for (int j = 0; j < kJointsPerLeg; ++j) t.limit(phys_joint_name(j), r.limits[static_cast<std::size_t>(j)]);
    t.reject_unknown();
  }
  {
    TableReader t(sub_table(root, "stance", where), where, "stance");
    for (int j = 0; j < kJointsPerLeg; ++j) t.number(phys_joint_name(j), r.stance[static_cast<std::size_t>(j)]);
    t.reject_unknown();
  }
  {
    TableReader t(sub_table(root, "servo", where), where, "servo");
    t.number("kp", r.servo.kp);
    t.number("max_speed", r.servo.max_speed);
    t.number("max_torque", r.servo.max_torque);
    t.reject_unknown();
  }
  {
    TableReader t(sub_table(root, "contact", where), where, "contact");
    t.number("stiffness", r.contact.stiffness);
    t.number("damping", r.contact.damping);
    t.integer("max_contacts", r.contact.max_contacts);
    t.reject_unknown();
  }
  validate_robot(r, where);
  return r;
}

Robot load_robot_file(const std::filesystem::path& path) {
  return parse_robot_toml(read_file(path), path.string());
}

std::string robot_to_toml(const Robot& r) {
  std::ostringstream s;
  s << "name = " << toml_basic_string(r.name) << "\n\n";
  s << "[torso]\nsize = " << toml_vec(r.torso_size.data(), 3) << "\nmass = " << toml_double(r.torso_mass) << "\n\n";
  s << "[hip]\noffset = " << toml_vec(r.hip_offset.data(), 3) << "\n\n";
  s << "[thigh]\nlength = " << toml_double(r.thigh_length) << "\nradius = " << toml_double(r.thigh_radius)
    << "\nmass = " << toml_double(r.thigh_mass) << "\n\n";
  s << "[shank]\nlength = " << toml_double(r.shank_length) << "\nradius = " << toml_double(r.shank_radius)
    << "\nmass = " << toml_double(r.shank_mass) << "\n\n";
  s << "[foot]\nsize = " << toml_vec(r.foot_size.data(), 3) << "\noffset = " << toml_vec(r.foot_offset.data(), 3)
    << "\nmass = " << toml_double(r.foot_mass) << "\n\n";
  s << "[limits]\n";
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const auto& l = r.limits[static_cast<std::size_t>(j)];
    const double v[2] = {l.lo, l.hi};
    s << phys_joint_name(j) << " = " << toml_vec(v, 2) << "\n";
  }
  s << "\n[stance]\n";
  for (int j = 0; j < kJointsPerLeg; ++j) {
    s << phys_joint_name(j) << " = " << toml_double(r.stance[static_cast<std::size_t>(j)]) << "\n";
  }
  s << "\n[servo]\nkp = " << toml_double(r.servo.kp) << "\nmax_speed = " << toml_double(r.servo.max_speed)
    << "\nmax_torque = " << toml_double(r.servo.max_torque) << "\n\n";
  s << "[contact]\nstiffness = " << toml_double(r.contact.stiffness) << "\ndamping = "
    << toml_double(r.contact.damping) << "\nmax_contacts = " << r.contact.max_contacts << "\n";
  return s.str();
}

}  // namespace quadevo
