#include "rcmsim/control/controller.hpp"

namespace rcmsim::control {

const char* toString(Phase phase) {
  switch (phase) {
    case Phase::Approach: return "approach";
    case Phase::Insertion: return "insertion";
    case Phase::Done: return "done";
  }
  return "unknown";
}

const char* toString(ControlStatus status) {
  switch (status) {
    case ControlStatus::Ok: return "ok";
    case ControlStatus::TipAtIncision: return "tip_at_incision";
    case ControlStatus::TipBesideAxis: return "tip_beside_axis";
    case ControlStatus::MisalignmentTooLarge: return "misalignment_too_large";
    case ControlStatus::ToolPointsAway: return "tool_points_away";
    case ControlStatus::FlangeAtIncision: return "flange_at_incision";
    case ControlStatus::NonFiniteInput: return "non_finite_input";
    case ControlStatus::NumericalFailure: return "numerical_failure";
  }
  return "unknown";
}

bool brakeStep(RateLimiter& limiter, int dof, ControlStepResult& out) {
  out.twist_E.setZero();
  out.v_t_W.setZero();
  out.speed_scale = 0.0;
  out.qd_cmd.setZero(dof);
  out.limited = limiter.limit(out.qd_cmd, out.qd_cmd);
  return out.limited;
}

}  // namespace rcmsim::control
