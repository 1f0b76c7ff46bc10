#include "rcmsim/sim/integrator.hpp"

namespace rcmsim::sim {

const char* integratorName(Integrator i) {
  switch (i) {
    case Integrator::kImplicitFast:
      return "implicitfast";
    case Integrator::kImplicit:
      return "implicit";
  }
  return "?";
}

std::optional<Integrator> parseIntegrator(const std::string& name) {
  if (name == "implicitfast") return Integrator::kImplicitFast;
  if (name == "implicit") return Integrator::kImplicit;
  return std::nullopt;
}

}  // namespace rcmsim::sim
