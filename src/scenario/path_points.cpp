#include "rcmsim/scenario/path_points.hpp"

#include "rcmsim/control/path_fillet.hpp"

#include <cmath>

#include "message_format.hpp"
#include "rcmsim/scenario/scenario_error.hpp"
#include "rcmsim/control/trocar_frame.hpp"

namespace rcmsim::scenario {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

using detail::formatNumber;
using detail::formatVector;

std::vector<Eigen::Vector3d> helixPointsTrocar(const HelixConfig& helix, bool descending) {
  const double pitch = descending ? helix.pitch : 0.0;
  const double d = helix.entry_depth;
  const double r = helix.radius;
  const int n =
      std::max(1, static_cast<int>(std::ceil(helix.turns * helix.points_per_turn - 1e-9)));
  const double theta_end = 2.0 * kPi * helix.turns;

  // origin, straight entry, radial lead-in, then the turns (the lead-in end is theta = 0)
  std::vector<Eigen::Vector3d> p_R;
  p_R.reserve(static_cast<std::size_t>(n) + 3);
  p_R.emplace_back(0.0, 0.0, 0.0);
  p_R.emplace_back(0.0, 0.0, -d);
  p_R.emplace_back(r, 0.0, -d);
  for (int k = 1; k <= n; ++k) {
    const double theta = theta_end * k / n;
    p_R.emplace_back(r * std::cos(theta), r * std::sin(theta), -d - pitch * theta / (2.0 * kPi));
  }
  return p_R;
}

std::vector<Eigen::Vector3d> pathPointsTrocar(const Scenario& s) {
  const auto fail = [&](const std::string& key, const std::string& message) {
    throw ScenarioError(s.source, key, message + detail::overrideNote(s.overrides, key));
  };
  const bool generated = s.path.type == PathType::kHelix || s.path.type == PathType::kCircle;
  if (generated && s.path.frame == PathFrame::kWorld) {
    fail("path.frame", std::string("'world' is only for polyline and csv paths (a ") +
                           toString(s.path.type) + " is generated in the trocar frame)");
  }
  if (!s.trocar.normal.allFinite() || !(s.trocar.normal.norm() > 1e-9)) {
    fail("trocar.normal", formatVector(s.trocar.normal) + " must be a finite non-zero vector");
  }
  const Eigen::Isometry3d X_WR = control::trocarFrameWorld(s.trocar.position, s.trocar.normal);

  // the points in the trocar frame
  std::vector<Eigen::Vector3d> p_R;
  if (generated) {
    p_R = helixPointsTrocar(s.path.helix, s.path.type == PathType::kHelix);
  } else {
    p_R.reserve(s.path.points.size());
    const Eigen::Isometry3d X_RW = X_WR.inverse();
    for (const Eigen::Vector3d& p : s.path.points) {
      p_R.push_back(s.path.frame == PathFrame::kWorld ? Eigen::Vector3d(X_RW * p) : p);
    }
  }

  // names a point by its key (given points) or by its index in the generated polyline
  const auto pointKey = [&](std::size_t i) {
    return generated ? std::string("path") : "path.points[" + std::to_string(i) + "]";
  };
  const auto pointText = [&](std::size_t i) {
    std::string t = formatVector(p_R[i]) + " m in the trocar frame";
    if (s.path.frame == PathFrame::kWorld)
      t = formatVector(s.path.points[i]) + " m in the world (" + t + ")";
    if (generated) t = "generated point " + std::to_string(i) + " " + t;
    if (s.path.type == PathType::kCsv) t += " (row " + std::to_string(i + 1) + " of path.file)";
    return t;
  };

  if (p_R.size() < 2) {
    fail(generated                       ? "path"
         : s.path.type == PathType::kCsv ? "path.file"
                                         : "path.points",
         std::to_string(p_R.size()) + " point(s), expected at least 2 distinct points (m)");
  }
  for (std::size_t i = 0; i < p_R.size(); ++i) {
    if (!p_R[i].allFinite()) fail(pointKey(i), pointText(i) + " must be finite");
  }
  if (p_R[0].norm() > kPathStartTolerance) {
    fail(pointKey(0), pointText(0) + " must be the incision point (0, 0, 0) within " +
                          formatNumber(kPathStartTolerance) +
                          " m: paths begin at the incision point");
  }
  for (std::size_t i = 0; i < p_R.size(); ++i) {
    if (p_R[i].z() > kPathInsideTolerance) {
      fail(pointKey(i), pointText(i) + " is outside the body: z must be <= 0 in the trocar frame");
    }
    if (i > 0 && (p_R[i] - p_R[i - 1]).norm() < kPathMinSegment) {
      fail(pointKey(i), pointText(i) + " repeats the previous point (zero-length segment)");
    }
    if (!(p_R[i].norm() < s.tool.length)) {
      fail(pointKey(i), pointText(i) + " is " + formatNumber(p_R[i].norm()) +
                            " m from the incision point, must be < tool.length " +
                            formatNumber(s.tool.length) + " m");
    }
  }
  // corners rounded last, so that errors above name the points as the user gave them
  return control::filletCorners(p_R, s.path.corner_radius);
}

std::vector<Eigen::Vector3d> pathPointsWorld(const Scenario& s) {
  std::vector<Eigen::Vector3d> p_W = pathPointsTrocar(s);
  const Eigen::Isometry3d X_WR = control::trocarFrameWorld(s.trocar.position, s.trocar.normal);
  for (Eigen::Vector3d& p : p_W) p = X_WR * p;
  return p_W;
}

}  // namespace rcmsim::scenario
