// The paper's insertion law: the tip task in the null space of the alignment task.
#pragma once

#include "rcmsim/control/insertion_law.hpp"

namespace rcmsim::control {

/// ControlMethod::TaskPriority (Dahroug et al., eqs 15-18 and 34, corrected sign of eq 15):
///   tau = tau1 + N T v_t,  tau1 = -lambda L^+ e1,
/// T the insertion task's geometric solution (InsertionTask), which moves the tip at v_t and the
/// shaft point at R only along the axis, and N = I - L^+ L the alignment task's null-space
/// projector. Between min_insertion_depth d0 and 2 d0 the full solution is blended over the
/// axial-only one (insertionDepthBlend). tau_f = tau1, T_W = N T R_EW (world axes).
class TaskPriorityLaw final : public InsertionLaw {
 public:
  const char* name() const override { return "task_priority"; }
  void compute(const InsertionGeometry& geometry, InsertionLawOutput& out) override;
};

}  // namespace rcmsim::control
