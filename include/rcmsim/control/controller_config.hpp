// Configuration of the RCM task controller and its joint mapping (plain struct, SI units).
#pragma once

#include "rcmsim/control/command_limits.hpp"

namespace rcmsim::control {

/// How the alignment task's pseudo-inverse and null-space projector are computed. Both give the
/// same numbers (to about 1e-15); Svd is the reference variant kept for benchmarks and tests.
enum class NullSpaceMethod {
  Analytic,  ///< closed forms: L^+ = L^T (L L^T + a a^T)^-1 and N = K K^T from a 4-column basis
  Svd,       ///< JacobiSVD of L: rank-aware pseudo-inverse and N = I - V_r V_r^T
};

/// Which law resolves the RCM and the tip path in the insertion phase (docs/controllers.md).
/// All three share the approach, the phases, the path follower, the command limits and the
/// joint mapping; they differ in how the flange twist is made from the RCM error and the tip
/// velocity the path asks for.
enum class ControlMethod {
  TaskPriority,       ///< the paper: the tip task in the null space of the alignment task
  AugmentedJacobian,  ///< Aghakhani et al. 2013: tip and RCM point stacked, lambda a variable
  Weighted,           ///< one damped weighted least-squares solve over RCM and tip tasks
};

/// Returns "task_priority", "augmented_jacobian" or "weighted".
const char* toString(ControlMethod method);

/// Gains of ControlMethod::AugmentedJacobian. The defaults are the task-priority defaults of the
/// same roles (k_task = -beta, k_rcm = lambda), so that a comparison runs at equal bandwidth.
struct AugmentedJacobianGains {
  double k_task{10.0};  ///< 1/s, tip return-to-path gain (the follower's -beta for this method)
  double k_rcm{10.0};   ///< 1/s, RCM point gain: p_rcm -> R as exp(-k_rcm t)
  double damping{5e-3};  ///< m, DLS damping mu0 of J_a, and the smallest singular value below
                         ///< which it starts
};

/// Weights of ControlMethod::Weighted: minimise
///   w_rcm^2 |d(|ER| e1)/dt + lambda |ER| e1|^2 + w_path^2 |v_T - v_t|^2 + damping^2 |tau|^2.
/// Both tasks are in m/s (|ER| e1 is the tool's lateral offset at R to first order), so the
/// weights are dimensionless; only their ratio and the damping matter.
struct WeightedGains {
  double w_rcm{10.0};     ///< 1, weight of the RCM (alignment) task
  double w_path{1.0};     ///< 1, weight of the tip-velocity task
  double damping{5e-3};   ///< m (mixed units of the stacked task matrix), Tikhonov damping
};

/// Gains, tolerances and guard thresholds of ControlStack. The defaults are the paper's
/// experiment (control period 0.1 s): lambda 10, approach gain 0.3, beta -10, v_tissue 3 mm/s,
/// approach tolerance 0.1 mm. With lambda*dt = 1 and beta*dt = -1 those gains are dead-beat for
/// an Euler step; for a 1 kHz dynamic loop choose gains for the actuators instead.
struct ControllerConfig {
  double lambda{10.0};               ///< 1/s, alignment task gain (e1 decays as exp(-lambda t))
  double approach_gain{0.3};         ///< 1/s, tip-to-incision point tracking gain (approach)
  double entry_alignment_gain{0.3};  ///< 1/s, approach: turn the tool about R onto the path's
                                     ///< first segment (0: off, the paper's approach)
  double beta{-10.0};                ///< 1/s, path error gain, must be < 0 (v_t = alpha K_s + beta d)
  double v_tissue{0.003};            ///< m/s, tip speed along the path during insertion
  double approach_tolerance{1e-4};   ///< m, |TR| below which the approach ends
  double path_end_tolerance{1e-4};   ///< m, arc length to the path end below which it is Done
  double min_insertion_depth{1e-3};  ///< m, |TR| below which only axial tip motion is commanded
  double min_axial_cosine{0.1};      ///< 1, |a.TR|/|TR| below which the insertion twist is refused
  double max_misalignment{1.0};      ///< rad, angle between a and u above which the arm holds
  NullSpaceMethod null_space{NullSpaceMethod::Analytic};  ///< how L^+ and its projector are made
  double svd_rank_tolerance{1e-9};   ///< 1, singular values below this * sigma_max count as zero
  double dls_max_damping{0.05};      ///< m (mixed units of J), damping at a singular configuration
  double dls_sigma_threshold{0.05};  ///< m, smallest singular value of J_E below which damping starts
  double joint_limit_gain{0.2};      ///< 1/s, self-motion gain pulling joints to mid-range
  double clearance_distance{0.05};   ///< m, the clearance task acts on a part nearer than this to
                                     ///< the patient or table (ControlStack::setClearance)
  double clearance_gain{2.0};        ///< 1/s, its gain: the part moves away at up to gain *
                                     ///< (distance - clearance); 0: off
  // command limits (docs/command-limits.md); the defaults keep the paper's unlimited controller
  LimitMode limit_mode{LimitMode::Report};  ///< Enforce: scale the secondary task, cap the
                                            ///< approach, rate-limit the command; Report: none
  CommandLimits limits{};            ///< per-joint velocity, acceleration and jerk limits
  double period{0.1};                ///< s, control period (finite differences, limiter)
  double max_tip_speed{0.02};        ///< m/s, approach (Enforce): tip speed cap
  double max_tool_angular_speed{0.3};  ///< rad/s, approach (Enforce): tool angular speed cap
  double corner_tolerance{2e-6};     ///< m, Enforce: largest cut of a vertex by the turning tip
  double limit_margin{0.5};          ///< 1, fraction of the acceleration and jerk limits the
                                     ///< speed scaling plans with (the rest absorbs the
                                     ///< feedback's own changes); the safety net uses all
  double path_lever_max{2.0};        ///< 1, Enforce, task_priority: the lateral part of the return-to-path
                                     ///< correction beta d acts at full gain only where the
                                     ///< lever |ER|/|TR| it acts through is at most this; nearer
                                     ///< the pivot its gain falls as |TR| (0: full gain always)
  bool servo_lead{true};            ///< Enforce: add S qdd of the plan to the command, S the
                                     ///< servos' lag from the robot's model (setServoLag)
  double speed_ramp_time_constants{5.0};  ///< 1, Enforce: the path speed goes from rest to
                                          ///< v_tissue in no less than this many 1/lambda
  ControlMethod method{ControlMethod::TaskPriority};  ///< the insertion law (docs/controllers.md)
  AugmentedJacobianGains augmented{};  ///< method AugmentedJacobian only
  WeightedGains weighted{};            ///< method Weighted only
  int path_window_segments{16};      ///< 1, segments searched ahead of the current one per step
  double path_jump_distance{0.005};  ///< m, window distance above which a global search is done

  /// Throws std::invalid_argument naming the field, the value and the expectation, e.g.
  /// "controller.beta: 3 must be < 0 1/s".
  void validate() const;
};

}  // namespace rcmsim::control
