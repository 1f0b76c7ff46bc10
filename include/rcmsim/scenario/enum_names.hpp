// One string table per scenario enum: its YAML spellings, in order. Loading, toString(), the
// scenario as YAML, the docs and the command line all read these.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "rcmsim/scenario/scenario.hpp"

namespace rcmsim::scenario {

/// The names of an enum's values (specialised per enum below).
template <typename E>
struct EnumNames;

#define RCMSIM_ENUM_NAMES(E, N, ...)                                         \
  template <>                                                               \
  struct EnumNames<E> {                                                     \
    static constexpr std::array<std::pair<const char*, E>, N> kTable{{__VA_ARGS__}}; \
  }

RCMSIM_ENUM_NAMES(Mode, 2, {"kinematic", Mode::kKinematic}, {"dynamic", Mode::kDynamic});
RCMSIM_ENUM_NAMES(KinematicIntegration, 2, {"pose", KinematicIntegration::kPose},
                  {"joint", KinematicIntegration::kJoint});
RCMSIM_ENUM_NAMES(NullspaceMethod, 2, {"analytic", NullspaceMethod::Analytic},
                  {"svd", NullspaceMethod::Svd});
RCMSIM_ENUM_NAMES(LimitsMode, 2, {"enforce", LimitsMode::Enforce}, {"report", LimitsMode::Report});
RCMSIM_ENUM_NAMES(PhysicsIntegrator, 2, {"implicitfast", PhysicsIntegrator::kImplicitFast},
                  {"implicit", PhysicsIntegrator::kImplicit});
RCMSIM_ENUM_NAMES(PathFrame, 2, {"trocar", PathFrame::kTrocar}, {"world", PathFrame::kWorld});
RCMSIM_ENUM_NAMES(PathType, 4, {"polyline", PathType::kPolyline}, {"helix", PathType::kHelix},
                  {"circle", PathType::kCircle}, {"csv", PathType::kCsv});
RCMSIM_ENUM_NAMES(IncisionEstimate, 3, {"nominal", IncisionEstimate::kNominal},
                  {"measured", IncisionEstimate::kMeasured}, {"tracker", IncisionEstimate::kTracker});
RCMSIM_ENUM_NAMES(ControlMethodKind, 3, {"task_priority", ControlMethodKind::TaskPriority},
                  {"augmented_jacobian", ControlMethodKind::AugmentedJacobian},
                  {"weighted", ControlMethodKind::Weighted});
RCMSIM_ENUM_NAMES(CameraView, 3, {"overview", CameraView::kOverview},
                  {"incision", CameraView::kIncision}, {"free", CameraView::kFree});

#undef RCMSIM_ENUM_NAMES

/// The YAML name of v ("?" for a value outside the table).
template <typename E>
const char* enumName(E v) {
  for (const auto& [name, value] : EnumNames<E>::kTable) {
    if (value == v) return name;
  }
  return "?";
}

/// Every (name, value) pair, in the table's order.
template <typename E>
std::vector<std::pair<std::string, E>> enumChoices() {
  std::vector<std::pair<std::string, E>> v;
  for (const auto& [name, value] : EnumNames<E>::kTable) v.emplace_back(name, value);
  return v;
}

/// The names joined by `sep` ("task_priority, augmented_jacobian, weighted").
template <typename E>
std::string enumNameList(const char* sep = ", ") {
  std::string s;
  for (const auto& [name, value] : EnumNames<E>::kTable) s += (s.empty() ? "" : sep) + std::string(name);
  return s;
}

}  // namespace rcmsim::scenario
