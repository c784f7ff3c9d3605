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

}  // namespace quadevo
