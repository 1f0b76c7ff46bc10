#include "rcmsim/scenario/geometry_warnings.hpp"

#include <cmath>
#include <cstdio>

#include "rcmsim/scenario/path_points.hpp"

namespace rcmsim::scenario {

std::vector<std::string> geometryWarnings(const Scenario& s) {
  std::vector<std::string> out;
  char buf[320];
  // the path across the tissue (trocar frame x, y): beyond the plate it runs through nothing
  const std::vector<Eigen::Vector3d> p_R = pathPointsTrocar(s);
  std::size_t worst = 0;
  double reach = 0.0;
  for (std::size_t i = 0; i < p_R.size(); ++i) {
    const double r = std::max(std::abs(p_R[i].x()), std::abs(p_R[i].y()));
    if (r > reach) {
      reach = r;
      worst = i;
    }
  }
  // with a patient the tissue is the abdomen (no plate): a path point outside it runs through
  // nothing
  if (s.patient.enabled) {
    const control::PatientGeometry g = patientGeometry(s);
    const std::vector<Eigen::Vector3d> p_W = pathPointsWorld(s);
    for (std::size_t i = 1; i < p_W.size(); ++i) {
      if (g.insideAbdomen(p_W[i])) continue;
      const bool given = (s.path.type == PathType::kPolyline || s.path.type == PathType::kCsv) &&
                         s.path.corner_radius == 0.0;
      const std::string key = given ? "path.points[" + std::to_string(i) + "]" : std::string("path");
      std::snprintf(buf, sizeof buf,
                    "%s: warning: %s: the path leaves the patient's abdomen (%.4g m from its "
                    "surface, outside)",
                    s.source.c_str(), key.c_str(), g.abdomenDistance(p_W[i]).distance_m);
      out.emplace_back(buf);
      break;
    }
  } else if (reach > kTissuePlateHalfSide) {
    // a given point by its index; a generated or rounded path's points are not the file's
    const bool given = (s.path.type == PathType::kPolyline || s.path.type == PathType::kCsv) &&
                       s.path.corner_radius == 0.0;
    const std::string key = given ? "path.points[" + std::to_string(worst) + "]" : std::string("path");
    std::snprintf(buf, sizeof buf,
                  "%s: warning: %s: the path reaches %.4g m across the tissue from the incision, "
                  "beyond the tissue plate (%.4g m each way in the trocar frame's x and y)",
                  s.source.c_str(), key.c_str(), reach, kTissuePlateHalfSide);
    out.emplace_back(buf);
  }
  // an incision below the arm's base: the arm reaches down past its own mount
  const double dz = s.trocar.position.z() - s.robot.base_pose.xyz.z();
  if (dz < 0.0) {
    std::snprintf(buf, sizeof buf,
                  "%s: warning: trocar.position: the incision point is %.4g m below the arm's "
                  "base (z %.4g m < robot.base_pose z %.4g m)",
                  s.source.c_str(), -dz, s.trocar.position.z(), s.robot.base_pose.xyz.z());
    out.emplace_back(buf);
  }
  return out;
}

}  // namespace rcmsim::scenario
