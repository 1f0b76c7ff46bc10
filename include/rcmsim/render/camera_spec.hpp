// Which camera a frame is rendered from: a named MJCF camera or a free orbit camera.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>

namespace rcmsim::render {

/// Camera selection for rendering.
///
/// A named camera refers to an MJCF <camera name="..."/> of the model (e.g. "overview",
/// "incision"). A free camera orbits the world point lookat_W at the given distance; azimuth
/// is measured about world +z from world +x, elevation is negative when looking down (MuJoCo's
/// mjvCamera convention). Angles in degrees, lengths in metres, frame W = MuJoCo world.
struct CameraSpec {
  enum class Type { kNamed, kFree };
  Type type{Type::kNamed};                          ///< named MJCF camera or free orbit camera
  std::string name{"overview"};                     ///< MJCF camera name (type kNamed)
  std::array<double, 3> lookat_W{0.55, 0.0, 0.25};  ///< m, orbit centre in world (type kFree)
  double distance{1.2};                             ///< m, camera to lookat_W (> 0, type kFree)
  double azimuth{90.0};                             ///< deg, about world +z (type kFree)
  double elevation{-25.0};                          ///< deg, in [-90, 90] (type kFree)

  /// Returns a spec for the MJCF camera with the given name.
  static CameraSpec named(const std::string& camera_name);
  /// Returns a free orbit camera spec (m, deg).
  static CameraSpec free(const std::array<double, 3>& lookat_W, double distance, double azimuth,
                         double elevation);

  /// Throws RenderError naming the field (prefixed by `field`) when a value is unusable.
  void validate(const std::string& field = "camera") const;
  /// Throws RenderError when a named camera does not exist in the model, listing the names.
  void validateAgainst(const mjModel* m, const std::string& field = "camera") const;
  /// Fills a MuJoCo camera from this spec; throws RenderError on an unknown camera name.
  void apply(const mjModel* m, mjvCamera* cam) const;
};

}  // namespace rcmsim::render
