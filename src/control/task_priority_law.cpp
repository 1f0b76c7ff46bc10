#include "rcmsim/control/task_priority_law.hpp"

#include <limits>

namespace rcmsim::control {

void TaskPriorityLaw::compute(const InsertionGeometry& g, InsertionLawOutput& out) {
  const AlignmentTaskData& align = *g.alignment;
  const ControllerConfig& cfg = *g.config;
  out.tau_f = align.tau1;
  out.status = InsertionStatus::Ok;
  if (!g.need_tip_map) {
    out.T_W.setZero();
    return;
  }
  Eigen::Matrix<double, 6, 3> T_E;
  // between min_insertion_depth d0 and 2 d0 the full law is blended in smoothly over the
  // axial-only one it replaces, so that the lateral motion does not start with a step
  const double d0 = cfg.min_insertion_depth;
  const double w_full = insertionDepthBlend(g.tip_to_incision_m, d0);
  InsertionStatus ins = InsertionStatus::Ok;
  for (int c = 0; c < 3; ++c) {
    const Eigen::Vector3d e_E = g.R_EW.col(c);  // world axis c in E
    T_E.col(c) = InsertionTask::twist(e_E, g.TR_E, g.ET_E, g.a_E, d0, cfg.min_axial_cosine, ins);
    if (w_full < 1.0 && ins == InsertionStatus::Ok) {
      InsertionStatus axial_status = InsertionStatus::Ok;
      const Twist axial =
          InsertionTask::twist(e_E, g.TR_E, g.ET_E, g.a_E, std::numeric_limits<double>::infinity(),
                               cfg.min_axial_cosine, axial_status);
      T_E.col(c) = w_full * T_E.col(c) + (1.0 - w_full) * axial;
    }
  }
  out.T_W.noalias() = align.N * T_E;  // world tip velocity -> flange twist
  out.status = ins;
}

void TaskPriorityLaw::reportTwist(const InsertionGeometry& g, const Eigen::Vector3d* v_t_E,
                                  Twist& tau_E, InsertionStatus& status) {
  // eq (34): tau = tau1 + N tau2, tau2 the insertion task for v_t (zero when the tip rests)
  const AlignmentTaskData& align = *g.alignment;
  const ControllerConfig& cfg = *g.config;
  Twist tau2 = Twist::Zero();
  status = InsertionStatus::Ok;
  if (v_t_E != nullptr) {
    tau2 = InsertionTask::twist(*v_t_E, g.TR_E, g.ET_E, g.a_E, cfg.min_insertion_depth,
                                cfg.min_axial_cosine, status);
  }
  tau_E = align.tau1;
  tau_E.noalias() += align.N * tau2;
}

}  // namespace rcmsim::control
