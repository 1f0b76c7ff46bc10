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
/// In report mode the law is, by default, the paper's eq (34) as printed, tau = tau1 + N tau2
/// with tau2 = InsertionTask(v_t) unblended (Options::paper_report_twist); under the command
/// limits it is always the linear form above, which the time scaling needs.
class TaskPriorityLaw final : public InsertionLaw {
 public:
  /// The law's own options.
  struct Options {
    /// report mode: the paper's unblended eq (34) (true) or tau_f + T_W v_t (false)
    bool paper_report_twist{true};
  };
  TaskPriorityLaw() = default;
  explicit TaskPriorityLaw(const Options& options) : options_(options) {}
  const char* name() const override { return "task_priority"; }
  void compute(const InsertionGeometry& geometry, InsertionLawOutput& out) override;
  bool hasReportTwist() const override { return options_.paper_report_twist; }
  void reportTwist(const InsertionGeometry& geometry, const Eigen::Vector3d* v_t_E, Twist& tau_E,
                   InsertionStatus& status) override;
  /// The options it was built with.
  const Options& options() const { return options_; }

 private:
  Options options_{};
};

}  // namespace rcmsim::control
