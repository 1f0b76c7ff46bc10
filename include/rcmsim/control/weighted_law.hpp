// Soft priority: the RCM as one more weighted task in a damped least-squares solve.
#pragma once

#include "rcmsim/control/insertion_law.hpp"

namespace rcmsim::control {

/// ControlMethod::Weighted, how general IK libraries treat an RCM (a weighted task). In E:
///   A_r = |ER| L,          b_r = -lambda |ER| e1     (the alignment task in m/s: |ER| e1 is the
///                                                     tool's lateral offset at R to first order)
///   A_t = [I, -[ET]],      b_t = v_t_E               (the tip velocity)
///   tau = argmin w_rcm^2 |A_r tau - b_r|^2 + w_path^2 |A_t tau - b_t|^2 + mu^2 |tau|^2
///       = H^-1 (w_rcm^2 A_r^T b_r + w_path^2 A_t^T b_t),
///   H = w_rcm^2 A_r^T A_r + w_path^2 A_t^T A_t + mu^2 I   (LLT; mu = weighted.damping > 0,
///   needed because the roll about the axis is in the null space of both tasks).
/// Unlike TaskPriorityLaw the tip task may move the shaft at R: the RCM error grows with the
/// path's demand and shrinks as w_rcm / w_path grows. The tip velocity gets the same axial blend
/// near the pivot as the other laws (axialBlendMatrix).
class WeightedLaw final : public InsertionLaw {
 public:
  const char* name() const override { return "weighted"; }
  void compute(const InsertionGeometry& geometry, InsertionLawOutput& out) override;
};

}  // namespace rcmsim::control
