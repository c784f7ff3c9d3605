// MujocoEngine's model: the MJCF text of the robot (bodies, joints, servo
// rotors and tendons, foot geoms) and of the terrain (plane, boxes,
// heightfields), with every number written exactly (docs/robot.md#mujoco).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

#include "sim/mujoco/mujoco_engine.hpp"
#include "sim/mujoco/mujoco_model.hpp"

namespace quadevo {

using namespace mujoco_detail;  // NOLINT: this module's shared pieces (mujoco_model.hpp)

namespace mujoco_detail {

std::vector<HeightfieldBlock> course_blocks(const TerrainSpec& t, const HeightGrid& g) {
  std::vector<HeightfieldBlock> out;
  const int n = static_cast<int>(t.course.size());
  for (int i = 0; i < n; ++i) {
    const double start = course_segment_start(t, i);
    const double end = start + t.course[static_cast<std::size_t>(i)].length;
    HeightfieldBlock b;
    b.col_lo = i == 0 ? 0 : std::clamp(static_cast<int>(std::floor((start - g.x0) / g.spacing + 1e-9)), 0, g.nx - 2);
    b.col_hi = i + 1 == n ? g.nx - 1
                          : std::clamp(static_cast<int>(std::ceil((end - g.x0) / g.spacing - 1e-9)), b.col_lo + 1, g.nx - 1);
    b.friction = t.course[static_cast<std::size_t>(i)].friction;
    out.push_back(b);
  }
  return out;
}

void set_block_range(HeightfieldBlock& b, const HeightGrid& g) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = b.col_lo; ix <= b.col_hi; ++ix) {
      lo = std::min(lo, g.at(ix, iy));
      hi = std::max(hi, g.at(ix, iy));
    }
  b.lowest = lo;
  b.range = std::max(hi - lo, 1e-6);
}

}  // namespace mujoco_detail

namespace {

// ---- model constants (docs/robot.md#mujoco) ------------------------------------

constexpr double kGravity = 9.81;                // m/s^2
constexpr double kRoughPlaneDrop = 0.001;        // m the base plane sits below a heightfield (as ODE)
constexpr double kHeightfieldBase = 0.5;         // m, thickness of a heightfield below its lowest sample
// Servo, as ODE's: a velocity motor, a constraint that makes the joint's rate
// clamp(kp * error, +-max_speed) within the step, with at most max_torque.
// MuJoCo has no velocity motor, but its friction loss is such a bounded
// constraint towards a rate of 0. Each joint gets a rotor: a free hinge of
// its own (a body in the world, no geoms) with a huge armature, coupled to
// the joint by a fixed tendon (joint - rotor) whose friction loss is
// max_torque. step() sets the rotor's rate to the command; the tendon's
// friction then drives the joint's rate to the rotor's with at most
// max_torque, and the reaction barely changes the rotor (armature: rate
// change h * max_torque / kRotorArmature ~ 6e-5 rad/s per step).
// The joint servo (MujocoServo::kJoint) is the same row on the joint itself,
// with no rotor: step() shifts the row's reference acceleration from
// -B * rate to -B * (rate - command) between mj_step1 and mj_step2, so the
// row drives the joint's rate to the command instead of to 0 (B: the row's
// damping, measured from MuJoCo at the first step). 16 fewer dofs.
constexpr double kRotorArmature = 1000.0;        // kg*m^2
// The friction loss is a soft constraint: under a load f the joint slips at
// a rate ~ f * R with R = (1 - d) / d of the constraint's inverse inertia, so
// a held load leaves an angle error of f * R / kp. d = 0.999 (MuJoCo's
// default: 0.9) makes that ~1e-3 rad under a standing leg's load.
constexpr double kServoImpedance = 0.999;
constexpr double kRotorMass = 1e-6;              // kg, MuJoCo needs a mass on a moving body
constexpr double kRotorInertia = 1e-9;           // kg*m^2
// Contact: MuJoCo's soft constraint, time constant 3 physics steps (2 is
// MuJoCo's stability limit; at 2 the standing robot rocked and crept) and
// over-critical damping (ODE's spring-damper contact is overdamped too:
// ratio c / (2 sqrt(k m)) ~ 1.8 for a foot's share of the mass).
constexpr double kContactTimeSteps = 3.0;
constexpr double kContactDampingRatio = 2.0;
constexpr double kContactImpedance[3] = {0.99, 0.999, 0.001};  // solimp (dmin, dmax, width m)
constexpr int kSolverIterations = 50;            // Newton iterations at most (it converges in a few)
constexpr double kSolverTolerance = 1e-8;
constexpr int kNoslipIterations = 0;             // MuJoCo's no-slip pass: slower, and no steadier here
constexpr double kImpRatio = 1.0;                // MuJoCo's default; 5-10 made slopes worse
constexpr int kMaxContacts = 300;                // contact buffer (nconmax)
constexpr int kMaxConstraintRows = 1500;         // constraint buffer (njmax)



// MJCF text with every number written exactly (17 significant digits).
class Xml {
 public:
  Xml() { out_ << std::setprecision(17); }
  Xml& operator<<(const char* s) {
    out_ << s;
    return *this;
  }
  Xml& operator<<(const std::string& s) {
    out_ << s;
    return *this;
  }
  Xml& operator<<(double v) {
    out_ << v;
    return *this;
  }
  Xml& operator<<(char c) {
    out_ << c;
    return *this;
  }
  Xml& operator<<(int v) {
    out_ << v;
    return *this;
  }
  Xml& vec(const Vec3& v) {
    out_ << v[0] << ' ' << v[1] << ' ' << v[2];
    return *this;
  }
  Xml& quat(const std::array<double, 4>& q) {
    out_ << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3];
    return *this;
  }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }




void terrain_xml(Xml& assets, Xml& world, const TerrainSpec& t, const EngineSettings&) {
  auto geom_common = [&](double friction) {
    world << " friction=\"" << friction << " 0 0\"";
  };
  if (is_course(t)) {
    const HeightGrid g = course_height_grid(t);
    std::vector<HeightfieldBlock> blocks = course_blocks(t, g);
    const int n = static_cast<int>(blocks.size());
    for (int i = 0; i < n; ++i) {
      HeightfieldBlock& b = blocks[static_cast<std::size_t>(i)];
      set_block_range(b, g);
      const int ncol = b.col_hi - b.col_lo + 1;
      const double rx = 0.5 * (ncol - 1) * g.spacing, ry = 0.5 * (g.ny - 1) * g.spacing;
      assets << "    <hfield name=\"course" << i << "\" nrow=\"" << g.ny << "\" ncol=\"" << ncol << "\" size=\"" << rx
             << ' ' << ry << ' ' << b.range << ' ' << kHeightfieldBase << "\"/>\n";
      world << "    <geom name=\"course" << i << "\" type=\"hfield\" hfield=\"course" << i << "\" pos=\""
            << g.x0 + b.col_lo * g.spacing + rx << ' ' << g.y0 + ry << ' ' << b.lowest << "\"";
      geom_common(b.friction);
      world << "/>\n";
    }
    // Under the heightfields, 1 mm lower, the boxes of course_base_boxes()
    // (sim/terrain.hpp, as ODE): they carry a robot that leaves the heightfields' area.
    int i = 0;
    for (const CourseBox& b : course_base_boxes(t, kRoughPlaneDrop)) {
      world << "    <geom name=\"course_base" << i++ << "\" type=\"box\" size=\"" << 0.5 * b.length << ' '
            << 0.5 * b.width << ' ' << 0.5 * b.thickness << "\" pos=\"" << b.x << " 0 " << b.z << "\" quat=\"";
      world.quat(slope_quat(b.slope_deg));
      world << "\"";
      geom_common(b.friction);
      world << "/>\n";
    }
    return;
  }
  // The slope's plane (1 mm lower under a rough heightfield, as ODE).
  const double drop = t.rough ? kRoughPlaneDrop : 0.0;
  world << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" pos=\"";
  world.vec(slope_rotate(t.slope_deg, {0.0, 0.0, -drop}));
  world << "\" quat=\"";
  world.quat(slope_quat(t.slope_deg));
  world << "\"";
  geom_common(t.friction);
  world << "/>\n";
  if (t.rough) {
    const HeightGrid g = rough_height_grid(t);
    HeightfieldBlock b;
    b.col_hi = g.nx - 1;
    set_block_range(b, g);
    const double rx = 0.5 * (g.nx - 1) * g.spacing, ry = 0.5 * (g.ny - 1) * g.spacing;
    assets << "    <hfield name=\"rough\" nrow=\"" << g.ny << "\" ncol=\"" << g.nx << "\" size=\"" << rx << ' ' << ry << ' '
           << b.range << ' ' << kHeightfieldBase << "\"/>\n";
    // Centred on the area's middle in the slope frame (as ODE), lifted to its lowest sample.
    const double cx = 0.5 * (kRoughXMin + kRoughXMax);
    world << "    <geom name=\"rough\" type=\"hfield\" hfield=\"rough\" pos=\"";
    world.vec(slope_rotate(t.slope_deg, {cx, 0.0, b.lowest}));
    world << "\" quat=\"";
    world.quat(slope_quat(t.slope_deg));
    world << "\"";
    geom_common(t.friction);
    world << "/>\n";
  }
}

// The header: compiler, physics options and buffers, and the geom and joint defaults.
void options_xml(Xml& x, const EngineSettings& settings) {
  const double h = settings.step_seconds;
  const double contact_time = kContactTimeSteps * h;  // s
  x << "<mujoco model=\"quadevo\">\n";
  x << "  <compiler angle=\"radian\" inertiafromgeom=\"true\"/>\n";
  x << "  <option timestep=\"" << h << "\" gravity=\"0 0 " << -kGravity
    << "\" integrator=\"Euler\" jacobian=\"sparse\" solver=\"Newton\" cone=\"" << "pyramidal" << "\" iterations=\"" << kSolverIterations
    << "\" tolerance=\"" << kSolverTolerance << "\" noslip_iterations=\"" << kNoslipIterations << "\" impratio=\"" << kImpRatio << "\"/>\n";
  x << "  <size nconmax=\"" << kMaxContacts << "\" njmax=\"" << kMaxConstraintRows << "\"/>\n";
  // Terrain geoms: group 0, collide with the robot only. Robot geoms: group 1,
  // friction 0 (a contact takes the larger of its two geoms': the ground's).
  x << "  <default>\n";
  x << "    <geom contype=\"0\" conaffinity=\"1\" group=\"0\" condim=\"3\" solref=\"" << contact_time << ' '
    << kContactDampingRatio << "\" solimp=\"" << kContactImpedance[0] << ' ' << kContactImpedance[1] << ' '
    << kContactImpedance[2] << "\"/>\n";
  x << "    <default class=\"robot\">\n";
  x << "      <geom contype=\"1\" conaffinity=\"0\" group=\"1\" friction=\"" << "0 0 0" << "\"/>\n";
  x << "      <joint type=\"hinge\" limited=\"true\" damping=\"0\" armature=\"0\"/>\n";
  x << "    </default>\n";
  x << "  </default>\n";
}

// One leg under the torso: thigh, shank and foot with their hinges (in `world`),
// and for each hinge its servo's rotor body (`rotors`) and tendon (`tendons`).
void leg_xml(const Robot& r, int leg, MujocoServo servo_kind, Xml& world, Xml& rotors, Xml& tendons) {
  const std::string name = leg_name(leg);
  const double fx = is_hind(leg) ? -1.0 : 1.0;
  const double sy = is_right(leg) ? -1.0 : 1.0;
  const Vec3 hip{fx * r.hip_offset[0], sy * r.hip_offset[1], r.hip_offset[2]};
  const Vec3 foot_offset{r.foot_offset[0], sy * r.foot_offset[1], r.foot_offset[2]};
  auto joint = [&](int j, const Vec3& pos) {
    world << "<joint name=\"" << name << "." << phys_joint_name(j) << "\" pos=\"";
    world.vec(pos);
    // A MuJoCo hinge's angle is the child's rotation about its axis, so the
    // leg-local positive axis goes into the model as it is.
    world << "\" axis=\"";
    world.vec(positive_joint_axis(leg, j));
    world << "\" range=\"" << r.limits[static_cast<std::size_t>(j)].lo << ' ' << r.limits[static_cast<std::size_t>(j)].hi
          << "\"";
    if (servo_kind == MujocoServo::kJoint) {  // the joint's own friction loss is the servo (step() drives it)
      world << " frictionloss=\"" << r.servo.max_torque << "\" solimpfriction=\"" << kServoImpedance << ' '
            << kServoImpedance << " 0.001\"/>\n";
      return;
    }
    world << "/>\n";
    const std::string servo = name + "." + phys_joint_name(j);
    rotors << "    <body name=\"" << servo << ".rotor\"><inertial pos=\"0 0 0\" mass=\"" << kRotorMass
           << "\" diaginertia=\"" << kRotorInertia << ' ' << kRotorInertia << ' ' << kRotorInertia << "\"/><joint name=\""
           << servo << ".rotor\" type=\"hinge\" axis=\"0 0 1\" limited=\"false\" armature=\"" << kRotorArmature
           << "\"/></body>\n";
    tendons << "    <fixed name=\"" << servo << "\" frictionloss=\"" << r.servo.max_torque << "\" solimpfriction=\""
            << kServoImpedance << ' ' << kServoImpedance << " 0.001\"><joint joint=\"" << servo
            << "\" coef=\"1\"/><joint joint=\"" << servo << ".rotor\" coef=\"-1\"/></fixed>\n";
  };
  // Thigh: the universal hip is two hinges at the hip pivot, hip_y first
  // (on the torso side), then hip_x (as ODE's axis 1, axis 2).
  world << "      <body name=\"" << name << ".thigh\" childclass=\"robot\" pos=\"";
  world.vec(add(hip, {0, 0, -0.5 * r.thigh_length}));
  world << "\">\n        ";
  joint(kHipY, {0, 0, 0.5 * r.thigh_length});
  world << "        ";
  joint(kHipX, {0, 0, 0.5 * r.thigh_length});
  world << "        <geom name=\"" << name << ".thigh\" type=\"capsule\" size=\"" << r.thigh_radius << ' '
        << 0.5 * (r.thigh_length - 2 * r.thigh_radius) << "\" mass=\"" << r.thigh_mass << "\"/>\n";
  world << "        <body name=\"" << name << ".shank\" pos=\"0 0 " << -0.5 * r.thigh_length - 0.5 * r.shank_length
        << "\">\n          ";
  joint(kKnee, {0, 0, 0.5 * r.shank_length});
  world << "          <geom name=\"" << name << ".shank\" type=\"capsule\" size=\"" << r.shank_radius << ' '
        << 0.5 * (r.shank_length - 2 * r.shank_radius) << "\" mass=\"" << r.shank_mass << "\"/>\n";
  world << "          <body name=\"" << name << ".foot\" pos=\"";
  world.vec(add({0, 0, -0.5 * r.shank_length}, foot_offset));
  world << "\">\n            ";
  joint(kAnkle, {-foot_offset[0], -foot_offset[1], -foot_offset[2]});
  world << "            <geom name=\"" << name << ".foot\" type=\"box\" size=\"";
  world.vec({0.5 * r.foot_size[0], 0.5 * r.foot_size[1], 0.5 * r.foot_size[2]});
  world << "\" mass=\"" << r.foot_mass << "\"/>\n";
  world << "          </body>\n        </body>\n      </body>\n";
}

}  // namespace

std::string MujocoEngine::model_xml(const Robot& r, const TerrainSpec& terrain, const EngineSettings& settings) {
  Xml x, assets, world;
  options_xml(x, settings);
  terrain_xml(assets, world, terrain, settings);

  // Zero pose: torso at the origin, every leg straight down, all angles 0;
  // every body frame is world-aligned and sits at its centre of mass.
  world << "    <body name=\"torso\">\n";
  world << "      <freejoint name=\"torso\"/>\n";
  world << "      <geom name=\"torso\" class=\"robot\" type=\"box\" size=\"";
  world.vec({0.5 * r.torso_size[0], 0.5 * r.torso_size[1], 0.5 * r.torso_size[2]});
  world << "\" mass=\"" << r.torso_mass << "\"/>\n";
  Xml rotors, tendons;
  for (int leg = 0; leg < kLegs; ++leg) leg_xml(r, leg, settings.mujoco_servo, world, rotors, tendons);
  world << "    </body>\n";
  world << rotors.str();

  x << "  <asset>\n" << assets.str() << "  </asset>\n";
  x << "  <worldbody>\n" << world.str() << "  </worldbody>\n";
  if (settings.mujoco_servo == MujocoServo::kRotor) x << "  <tendon>\n" << tendons.str() << "  </tendon>\n";
  x << "</mujoco>\n";
  return x.str();
}

}  // namespace quadevo
