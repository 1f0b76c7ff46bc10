#include "rcmsim/render/scene_decor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rcmsim/render/render_error.hpp"

namespace rcmsim::render {

namespace {

bool validColour(const std::array<float, 4>& rgba) {
  return std::all_of(rgba.begin(), rgba.end(),
                     [](float c) { return std::isfinite(c) && c >= 0.0f && c <= 1.0f; });
}

// one decor geom in the next free scene slot; false when the scene is full
mjvGeom* nextGeom(mjvScene* scn, const std::array<float, 4>& rgba) {
  if (scn->ngeom >= scn->maxgeom) return nullptr;
  mjvGeom* g = scn->geoms + scn->ngeom;
  mjv_initGeom(g, mjGEOM_NONE, nullptr, nullptr, nullptr, rgba.data());
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->category = mjCAT_DECOR;
  g->segid = -1;
  g->emission = 0.6f;  // keep overlay colours bright regardless of lighting
  g->specular = 0.0f;
  return g;
}

bool addLine(mjvScene* scn, const std::array<float, 4>& rgba, double width_px,
             const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  if ((b - a).squaredNorm() == 0.0) return true;  // zero-length segment: nothing to draw
  mjvGeom* g = nextGeom(scn, rgba);
  if (g == nullptr) return false;
  mjv_makeConnector(g, mjGEOM_LINE, width_px, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  ++scn->ngeom;
  return true;
}

}  // namespace

void DecorStyle::validate() const {
  std::ostringstream msg;
  if (!validColour(path_rgba)) throw RenderError("decor.path_rgba: entries must be in [0, 1]");
  if (!validColour(trace_rgba)) throw RenderError("decor.trace_rgba: entries must be in [0, 1]");
  if (!validColour(incision_rgba)) {
    throw RenderError("decor.incision_rgba: entries must be in [0, 1]");
  }
  if (!(line_width_px > 0.0) || !std::isfinite(line_width_px)) {
    msg << "decor.line_width_px: " << line_width_px << " must be > 0 px";
    throw RenderError(msg.str());
  }
  if (!(incision_radius_m > 0.0) || !std::isfinite(incision_radius_m)) {
    msg << "decor.incision_radius_m: " << incision_radius_m << " must be > 0 m";
    throw RenderError(msg.str());
  }
}

SceneDecor::SceneDecor(const DecorStyle& style, double trace_min_spacing_m)
    : style_(style), trace_min_spacing_m_(trace_min_spacing_m) {
  style_.validate();
  if (!(trace_min_spacing_m >= 0.0) || !std::isfinite(trace_min_spacing_m)) {
    std::ostringstream msg;
    msg << "video.trace_min_spacing_m: " << trace_min_spacing_m << " must be >= 0 m";
    throw RenderError(msg.str());
  }
  path_W_.resize(kMaxPathSegments + 1);
  trace_W_.resize(kTraceCapacity);
}

void SceneDecor::setReferencePath(const std::vector<Eigen::Vector3d>& points_W) {
  for (std::size_t i = 0; i < points_W.size(); ++i) {
    if (!points_W[i].allFinite()) {
      throw RenderError("reference path point " + std::to_string(i) + " is not finite");
    }
  }
  // keep first and last point, pick evenly spaced indices in between
  const int n = static_cast<int>(points_W.size());
  const int kept = std::min(n, kMaxPathSegments + 1);
  for (int k = 0; k < kept; ++k) {
    const long idx = kept == 1 ? 0 : static_cast<long>(k) * (n - 1) / (kept - 1);
    path_W_[k] = points_W[static_cast<std::size_t>(idx)];
  }
  path_count_ = kept;
}

void SceneDecor::setIncisionPoint(const Eigen::Vector3d& p_WR) {
  if (!p_WR.allFinite()) throw RenderError("incision point is not finite");
  p_WR_ = p_WR;
  has_incision_ = true;
}

void SceneDecor::clearIncisionPoint() { has_incision_ = false; }

void SceneDecor::pushTipPoint(const Eigen::Vector3d& p_WT) {
  if (!p_WT.allFinite()) return;
  if (trace_count_ > 0) {
    const int last = (trace_head_ + kTraceCapacity - 1) % kTraceCapacity;
    if ((p_WT - trace_W_[last]).norm() < trace_min_spacing_m_) return;
  }
  trace_W_[trace_head_] = p_WT;
  trace_head_ = (trace_head_ + 1) % kTraceCapacity;
  trace_count_ = std::min(trace_count_ + 1, kTraceCapacity);
}

void SceneDecor::clearTrace() {
  trace_head_ = 0;
  trace_count_ = 0;
}

void SceneDecor::setVisible(bool path, bool trace, bool incision) {
  show_path_ = path;
  show_trace_ = trace;
  show_incision_ = incision;
}

void SceneDecor::setClearanceLine(bool show, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) {
  has_clearance_ = show && a_W.allFinite() && b_W.allFinite();
  clearance_a_W_ = a_W;
  clearance_b_W_ = b_W;
}

int SceneDecor::appendTo(mjvScene* scn) const {
  const int before = scn->ngeom;
  // reference path as a polyline
  if (show_path_) {
    for (int i = 0; i + 1 < path_count_; ++i) {
      if (!addLine(scn, style_.path_rgba, style_.line_width_px, path_W_[i], path_W_[i + 1])) {
        return scn->ngeom - before;
      }
    }
  }
  // tool-tip trace, oldest point first
  if (show_trace_ && trace_count_ > 1) {
    const int oldest = (trace_head_ + kTraceCapacity - trace_count_) % kTraceCapacity;
    for (int k = 0; k + 1 < trace_count_; ++k) {
      const Eigen::Vector3d& a = trace_W_[(oldest + k) % kTraceCapacity];
      const Eigen::Vector3d& b = trace_W_[(oldest + k + 1) % kTraceCapacity];
      if (!addLine(scn, style_.trace_rgba, style_.line_width_px, a, b)) {
        return scn->ngeom - before;
      }
    }
  }
  // the arm's nearest pair to the patient or the table
  if (has_clearance_ &&
      !addLine(scn, style_.clearance_rgba, style_.line_width_px, clearance_a_W_, clearance_b_W_)) {
    return scn->ngeom - before;
  }
  // incision marker sphere
  if (show_incision_ && has_incision_) {
    mjvGeom* g = nextGeom(scn, style_.incision_rgba);
    if (g != nullptr) {
      const mjtNum size[3] = {style_.incision_radius_m, style_.incision_radius_m,
                              style_.incision_radius_m};
      const mjtNum pos[3] = {p_WR_.x(), p_WR_.y(), p_WR_.z()};
      const mjtNum mat[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
      mjv_initGeom(g, mjGEOM_SPHERE, size, pos, mat, style_.incision_rgba.data());
      g->objtype = mjOBJ_UNKNOWN;
      g->objid = -1;
      g->category = mjCAT_DECOR;
      g->emission = 0.4f;
      ++scn->ngeom;
    }
  }
  return scn->ngeom - before;
}

}  // namespace rcmsim::render
