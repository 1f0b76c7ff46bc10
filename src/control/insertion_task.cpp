#include "rcmsim/control/insertion_task.hpp"

#include <cmath>

namespace rcmsim::control {

Twist InsertionTask::twist(const Eigen::Vector3d& v_t_E, const Eigen::Vector3d& TR_E,
                           const Eigen::Vector3d& ET_E, const Eigen::Vector3d& a_E,
                           double min_depth, double min_axial_cosine, InsertionStatus& status,
                           InsertionSign sign) {
  Twist tau = Twist::Zero();
  if (!v_t_E.allFinite() || !TR_E.allFinite() || !ET_E.allFinite() || !a_E.allFinite()) {
    status = InsertionStatus::NonFinite;
    return tau;
  }
  const double tr2 = TR_E.squaredNorm();
  const double tr = std::sqrt(tr2);

  // guard |TR| -> 0: the tip sits at the pivot and cannot move sideways; keep the axial part
  if (tr < min_depth) {
    status = InsertionStatus::TipAtIncision;
    tau.head<3>() = a_E.dot(v_t_E) * a_E;
    return tau;
  }
  // guard a.TR -> 0: R is beside the tool, gamma of eq (17) is undefined
  const double a_dot_tr = a_E.dot(TR_E);
  if (std::abs(a_dot_tr) < min_axial_cosine * tr) {
    status = InsertionStatus::TipBesideAxis;
    return tau;
  }

  // eq (17): gamma makes p = v_t + gamma a orthogonal to TR
  const double gamma_slide = -v_t_E.dot(TR_E) / a_dot_tr;
  const Eigen::Vector3d p = v_t_E + gamma_slide * a_E;
  // eq (15), corrected sign: w x TR = -p, so the body point at R moves at -gamma a only
  const double sgn = (sign == InsertionSign::Corrected) ? 1.0 : -1.0;
  const Eigen::Vector3d w = sgn * p.cross(TR_E) / tr2;
  // eq (18): the flange velocity that gives the tip velocity v_t
  tau.head<3>() = v_t_E - w.cross(ET_E);
  tau.tail<3>() = w;
  status = InsertionStatus::Ok;
  return tau;
}

}  // namespace rcmsim::control
