// RAII owners of MuJoCo's mjModel and mjData.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

namespace rcmsim::sim {

/// Deleter calling mj_deleteModel().
struct MjModelDeleter {
  void operator()(mjModel* m) const noexcept { mj_deleteModel(m); }
};

/// Deleter calling mj_deleteData().
struct MjDataDeleter {
  void operator()(mjData* d) const noexcept { mj_deleteData(d); }
};

/// Unique owner of an mjModel.
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
/// Unique owner of an mjData.
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;
/// Shared read-only model, for several plants (e.g. one per thread of a sweep) on one model.
using MjModelShared = std::shared_ptr<const mjModel>;

/// Allocates an mjData for `m` and returns its owner; throws WorldError if MuJoCo fails.
MjDataPtr makeData(const mjModel* m);

}  // namespace rcmsim::sim
