#include "sim/engine.hpp"

#include "core/error.hpp"

namespace quadevo {

const char* to_string(PhysicsSolver solver) {
  switch (solver) {
    case PhysicsSolver::kQuickStep: return "quickstep";
    case PhysicsSolver::kDantzig: return "dantzig";
  }
  return "?";
}

PhysicsSolver parse_solver(const std::string& text, const std::string& where) {
  if (text == "quickstep") return PhysicsSolver::kQuickStep;
  if (text == "dantzig") return PhysicsSolver::kDantzig;
  throw_input_error(where, "", "quickstep or dantzig", "'" + text + "'");
}

const char* to_string(MujocoServo servo) {
  switch (servo) {
    case MujocoServo::kRotor: return "rotor";
    case MujocoServo::kJoint: return "joint";
  }
  return "?";
}

MujocoServo parse_mujoco_servo(const std::string& text, const std::string& where) {
  if (text == "rotor") return MujocoServo::kRotor;
  if (text == "joint") return MujocoServo::kJoint;
  throw_input_error(where, "", "rotor or joint", "'" + text + "'");
}

const char* to_string(PhysicsEngine engine) {
  switch (engine) {
    case PhysicsEngine::kOde: return "ode";
    case PhysicsEngine::kMuJoCo: return "mujoco";
  }
  return "?";
}

PhysicsEngine parse_engine(const std::string& text, const std::string& where) {
  if (text == "ode") return PhysicsEngine::kOde;
  if (text == "mujoco") return PhysicsEngine::kMuJoCo;
  throw_input_error(where, "", "ode or mujoco", "'" + text + "'");
}

std::unique_ptr<Engine> make_engine(const Robot& robot, const TerrainSpec& terrain, const EngineSettings& settings) {
  switch (settings.engine) {
    case PhysicsEngine::kOde: return make_ode_engine(robot, terrain, settings);
    case PhysicsEngine::kMuJoCo: return make_mujoco_engine(robot, terrain, settings);
  }
  throw_input_error("engine settings", "engine", "ode or mujoco", std::to_string(static_cast<int>(settings.engine)));
}

}  // namespace quadevo
