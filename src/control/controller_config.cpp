#include "rcmsim/control/controller_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rcmsim::control {
namespace {

[[noreturn]] void fail(const char* field, double value, const char* expectation) {
  std::ostringstream os;
  os << "control." << field << ": " << value << " must be " << expectation;
  throw std::invalid_argument(os.str());
}

void positive(const char* field, double value, const char* unit) {
  if (!std::isfinite(value) || !(value > 0.0)) fail(field, value, (std::string("> 0 ") + unit).c_str());
}

void nonNegative(const char* field, double value, const char* unit) {
  if (!std::isfinite(value) || !(value >= 0.0)) fail(field, value, (std::string(">= 0 ") + unit).c_str());
}

}  // namespace

const char* toString(ControlMethod method) {
  switch (method) {
    case ControlMethod::TaskPriority: return "task_priority";
    case ControlMethod::AugmentedJacobian: return "augmented_jacobian";
    case ControlMethod::Weighted: return "weighted";
  }
  return "unknown";
}

void ControllerConfig::validate() const {
  positive("lambda", lambda, "1/s");
  positive("approach_gain", approach_gain, "1/s");
  nonNegative("entry_alignment_gain", entry_alignment_gain, "1/s");
  if (!std::isfinite(beta) || !(beta < 0.0)) fail("beta", beta, "< 0 1/s");
  positive("v_tissue", v_tissue, "m/s");
  if (!(v_tissue <= 1.0)) fail("v_tissue", v_tissue, "<= 1 m/s (surgical tissue speeds are mm/s to cm/s)");
  positive("approach_tolerance", approach_tolerance, "m");
  positive("path_end_tolerance", path_end_tolerance, "m");
  nonNegative("min_insertion_depth", min_insertion_depth, "m");
  if (!std::isfinite(min_axial_cosine) || !(min_axial_cosine > 0.0 && min_axial_cosine < 1.0)) {
    fail("min_axial_cosine", min_axial_cosine, "in (0, 1)");
  }
  if (!std::isfinite(max_misalignment) || !(max_misalignment > 0.0 && max_misalignment < 1.5)) {
    fail("max_misalignment", max_misalignment, "in (0, 1.5) rad (below pi/2, where L loses rank)");
  }
  if (null_space != NullSpaceMethod::Analytic && null_space != NullSpaceMethod::Svd) {
    fail("null_space", static_cast<double>(static_cast<int>(null_space)), "Analytic or Svd");
  }
  if (!std::isfinite(svd_rank_tolerance) || !(svd_rank_tolerance > 0.0 && svd_rank_tolerance < 1.0)) {
    fail("svd_rank_tolerance", svd_rank_tolerance, "in (0, 1)");
  }
  nonNegative("dls_max_damping", dls_max_damping, "m");
  positive("dls_sigma_threshold", dls_sigma_threshold, "m");
  nonNegative("joint_limit_gain", joint_limit_gain, "1/s");
  nonNegative("path_lever_max", path_lever_max, "(0: off)");
  positive("clearance_distance", clearance_distance, "m");
  nonNegative("clearance_gain", clearance_gain, "1/s");
  if (path_window_segments < 1) fail("path_window_segments", path_window_segments, ">= 1");
  positive("path_jump_distance", path_jump_distance, "m");
  if (limit_mode != LimitMode::Enforce && limit_mode != LimitMode::Report) {
    fail("limit_mode", static_cast<double>(static_cast<int>(limit_mode)), "Enforce or Report");
  }
  limits.validate();
  positive("period", period, "s");
  positive("max_tip_speed", max_tip_speed, "m/s");
  positive("max_tool_angular_speed", max_tool_angular_speed, "rad/s");
  positive("corner_tolerance", corner_tolerance, "m");
  positive("speed_ramp_time_constants", speed_ramp_time_constants, "(time constants 1/lambda)");
  if (method != ControlMethod::TaskPriority && method != ControlMethod::AugmentedJacobian &&
      method != ControlMethod::Weighted) {
    fail("method", static_cast<double>(static_cast<int>(method)),
         "TaskPriority, AugmentedJacobian or Weighted");
  }
  positive("augmented.k_task", augmented.k_task, "1/s");
  positive("augmented.k_rcm", augmented.k_rcm, "1/s");
  positive("augmented.damping", augmented.damping, "m");
  positive("weighted.w_rcm", weighted.w_rcm, "(dimensionless)");
  positive("weighted.w_path", weighted.w_path, "(dimensionless)");
  positive("weighted.damping", weighted.damping, "m");
  if (!std::isfinite(limit_margin) || !(limit_margin > 0.0 && limit_margin <= 1.0)) {
    fail("limit_margin", limit_margin, "in (0, 1]");
  }
}

}  // namespace rcmsim::control
