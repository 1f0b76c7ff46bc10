#include "rcmsim/render/camera_spec.hpp"

#include <cmath>
#include <sstream>

#include "rcmsim/render/render_error.hpp"

namespace rcmsim::render {

CameraSpec CameraSpec::named(const std::string& camera_name) {
  CameraSpec spec;
  spec.type = Type::kNamed;
  spec.name = camera_name;
  return spec;
}

CameraSpec CameraSpec::free(const std::array<double, 3>& lookat_W, double distance, double azimuth,
                            double elevation) {
  CameraSpec spec;
  spec.type = Type::kFree;
  spec.name.clear();
  spec.lookat_W = lookat_W;
  spec.distance = distance;
  spec.azimuth = azimuth;
  spec.elevation = elevation;
  return spec;
}

void CameraSpec::validate(const std::string& field) const {
  std::ostringstream msg;
  if (type == Type::kNamed) {
    if (name.empty()) throw RenderError(field + ".name: '' must name a camera of the model");
    return;
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(lookat_W[i])) {
      msg << field << ".lookat[" << i << "]: " << lookat_W[i] << " must be finite m";
      throw RenderError(msg.str());
    }
  }
  if (!(distance > 0.0) || !std::isfinite(distance)) {
    msg << field << ".distance: " << distance << " must be > 0 m";
    throw RenderError(msg.str());
  }
  if (!std::isfinite(azimuth)) {
    msg << field << ".azimuth: " << azimuth << " must be finite deg";
    throw RenderError(msg.str());
  }
  if (!(elevation >= -90.0 && elevation <= 90.0)) {
    msg << field << ".elevation: " << elevation << " must be in [-90, 90] deg";
    throw RenderError(msg.str());
  }
}

void CameraSpec::validateAgainst(const mjModel* m, const std::string& field) const {
  validate(field);
  if (type != Type::kNamed) return;
  if (m == nullptr) throw RenderError(field + ": no model to look camera '" + name + "' up in");
  if (mj_name2id(m, mjOBJ_CAMERA, name.c_str()) >= 0) return;
  // list the cameras the model has, so that the message says what would work
  std::ostringstream msg;
  msg << "Unknown " << field << ".name: '" << name << "' (model cameras:";
  if (m->ncam == 0) msg << " none";
  for (int i = 0; i < m->ncam; ++i) {
    const char* cam_name = mj_id2name(m, mjOBJ_CAMERA, i);
    msg << (i ? ", " : " ") << (cam_name ? cam_name : "<unnamed>");
  }
  msg << ")";
  throw RenderError(msg.str());
}

void CameraSpec::apply(const mjModel* m, mjvCamera* cam) const {
  validateAgainst(m);
  mjv_defaultCamera(cam);
  if (type == Type::kNamed) {
    cam->type = mjCAMERA_FIXED;
    cam->fixedcamid = mj_name2id(m, mjOBJ_CAMERA, name.c_str());
    return;
  }
  cam->type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam->lookat[i] = lookat_W[i];
  cam->distance = distance;
  cam->azimuth = azimuth;
  cam->elevation = elevation;
}

}  // namespace rcmsim::render
