#include "rcmsim/control/initial_configuration.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "rcmsim/control/kinematics.hpp"

namespace rcmsim::control {
namespace {

constexpr double kPi = 3.14159265358979323846;

// a small fixed generator (splitmix64): the same sequence on every platform
struct SplitMix {
  std::uint64_t s;
  double uniform() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
  }
};

double lowerOf(const RevoluteJoint& j) { return j.limited() ? j.q_min : -kPi; }
double upperOf(const RevoluteJoint& j) { return j.limited() ? j.q_max : kPi; }

// the smallest distance to a limit as a fraction of the range (1 for continuous joints)
double clearance(const ArmModel& arm, const JointVector& q) {
  double c = 1.0;
  for (int i = 0; i < arm.dof; ++i) {
    const RevoluteJoint& j = arm.joints[i];
    if (!j.limited()) continue;
    const double range = j.q_max - j.q_min;
    c = std::min(c, std::min(q[i] - j.q_min, j.q_max - q[i]) / range);
  }
  return c;
}

struct Solve {
  bool converged{false};
  JointVector q;
};

Solve solveFrom(const ArmModel& arm, const ToolModel& tool, const Eigen::Vector3d& p_target,
                const Eigen::Vector3d& a_target, JointVector q, const InitialConfigurationRequest& req,
                bool pull_to_mid) {
  const int n = arm.dof;
  KinematicsData kin;
  ArmJacobian J_W;
  JointVector mid(n), lo(n), hi(n);
  for (int i = 0; i < n; ++i) {
    const RevoluteJoint& j = arm.joints[i];
    mid[i] = 0.5 * (lowerOf(j) + upperOf(j));
    // stay inside the limits while iterating (a hair inside the required margin)
    const double m = j.limited() ? 0.5 * req.limit_margin * (j.q_max - j.q_min) : 0.0;
    lo[i] = j.limited() ? j.q_min + m : -INFINITY;
    hi[i] = j.limited() ? j.q_max - m : INFINITY;
  }
  const Eigen::Vector3d p_FT = tool.p_FT();
  Solve out;
  // the self-motion pull goes on while the error is large; the last steps polish without it
  // (a damped inverse's projector is not exact, so the pull alone keeps a ~1e-7 error)
  bool polish = false;
  for (int it = 0; it < req.max_iterations; ++it) {
    forwardKinematics(arm, q, kin);
    const Eigen::Vector3d p = kin.X_WF * p_FT;
    const Eigen::Vector3d a = kin.X_WF.linear() * tool.axis_F;
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = p_target - p;
    e.tail<3>() = a.cross(a_target);
    const double e_pos = e.head<3>().norm();
    const double e_ang = std::atan2(e.tail<3>().norm(), a.dot(a_target));
    if (e_pos < 1e-10 && e_ang < 1e-10) {
      out.converged = true;
      break;
    }
    if (e_pos < 1e-5 && e_ang < 1e-5) polish = true;
    pointJacobianWorld(arm, kin, p_FT, J_W);
    // the axis' rotation about itself is free: only the rows across it
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - a * a.transpose();
    ArmJacobian J(6, n);
    J.topRows<3>() = J_W.topRows<3>();
    J.bottomRows<3>() = P * J_W.bottomRows<3>();
    // the error, capped per step (5 cm, 0.3 rad) so that the linearisation holds
    const double s = std::min({1.0, 0.05 / std::max(e_pos, 1e-300), 0.3 / std::max(e_ang, 1e-300)});
    const Eigen::Matrix<double, 6, 1> e_step = s * e;
    const Eigen::Matrix<double, 6, 6> JJt =
        J * J.transpose() + (polish ? 1e-12 : 1e-6) * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(JJt);
    const ArmJacobianInverse J_pinv = J.transpose() * ldlt.solve(Eigen::Matrix<double, 6, 6>::Identity());
    JointVector dq = J_pinv * e_step;
    // self-motion towards mid-range (none for continuous joints)
    JointVector pull(n);
    for (int i = 0; i < n; ++i) {
      pull[i] = arm.joints[i].limited() && pull_to_mid && !polish ? 0.2 * (mid[i] - q[i]) : 0.0;
    }
    dq += pull - J_pinv * (J * pull);
    q += dq;
    for (int i = 0; i < n; ++i) q[i] = std::clamp(q[i], lo[i], hi[i]);
  }
  // a continuous joint's angle in [-pi, pi]: the same pose, and the angle a user reads and the
  // CSV records starts where one expects it (the search may wander several turns)
  for (int i = 0; i < n; ++i) {
    if (!arm.joints[i].limited()) q[i] = std::remainder(q[i], 2.0 * kPi);
  }
  out.q = q;
  return out;
}

}  // namespace

InitialConfigurationResult findInitialConfiguration(const ArmModel& arm, const ToolModel& tool,
                                                    const InitialConfigurationRequest& req) {
  arm.validate();
  tool.validate();
  InitialConfigurationResult best;
  const Eigen::Vector3d n_W = req.n_W.normalized();
  const Eigen::Vector3d a_target = -n_W;
  const int n = arm.dof;
  // standoffs: the middle of the band first, then outwards
  const double d_mid = 0.5 * (req.standoff_min + req.standoff_max);
  const double d_half = 0.5 * (req.standoff_max - req.standoff_min);
  const double standoffs[5] = {d_mid, d_mid - 0.5 * d_half, d_mid + 0.5 * d_half, req.standoff_min,
                               req.standoff_max};
  double best_score = -INFINITY;
  for (double d : standoffs) {
    const Eigen::Vector3d p_target = req.p_WR + d * n_W;
    SplitMix rng{0x5eed0000ull};
    for (int k = 0; k < req.seeds; ++k) {
      JointVector q0(n);
      for (int i = 0; i < n; ++i) {
        const RevoluteJoint& j = arm.joints[i];
        const double lo = lowerOf(j), hi = upperOf(j);
        // the first start is mid-range; the others spread over the middle 80 % of the range
        q0[i] = k == 0 ? 0.5 * (lo + hi) : lo + (0.1 + 0.8 * rng.uniform()) * (hi - lo);
      }
      // with the self-motion towards mid-range first; where mid-range is singular (an arm whose
      // zero wrist lines its axes up) that lands on the singularity, and the start point's own
      // self-motion, kept, is tried instead
      Solve s;
      double c = 0.0, sigma = 0.0;
      bool ok = false;
      for (const bool pull : {true, false}) {
        s = solveFrom(arm, tool, p_target, a_target, q0, req, pull);
        if (!s.converged) continue;
        c = clearance(arm, s.q);
        if (c < req.limit_margin) continue;
        KinematicsData kin;
        forwardKinematics(arm, s.q, kin);
        ArmJacobian J_E;
        flangeJacobianFlange(arm, kin, J_E);
        sigma = Eigen::JacobiSVD<ArmJacobian>(J_E).singularValues()[5];
        // a start at (or next to) a singularity: the controller's first commands would be large
        if (sigma < req.min_sigma) continue;
        ok = true;
        break;
      }
      if (!ok) continue;
      // clearance first, conditioning as the tie-break (a well-conditioned start matters as
      // much: a near-singular one makes the first commands large)
      const double score = std::min(c, 0.25) + 0.5 * std::min(sigma, 0.2);
      if (score > best_score) {
        best_score = score;
        best.found = true;
        best.q = s.q;
        best.standoff = d;
        best.limit_clearance = c;
        best.sigma_min = sigma;
      }
    }
    if (best.found) break;
  }
  if (!best.found) {
    std::ostringstream os;
    os << "no configuration puts the tool tip " << req.standoff_min * 1e3 << " to "
       << req.standoff_max * 1e3
       << " mm above the incision with the tool along the normal, every joint at least "
       << req.limit_margin * 100 << " % of its range from its limits and sigma_min >= " << req.min_sigma
       << " (" << req.seeds
       << " start points); move the trocar within reach or give robot.initial_q";
    best.reason = os.str();
  }
  return best;
}

}  // namespace rcmsim::control
