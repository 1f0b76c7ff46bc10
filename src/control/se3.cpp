#include "rcmsim/control/se3.hpp"

#include <cmath>

namespace rcmsim::control {

Eigen::Matrix3d skew(const Eigen::Vector3d& x) {
  Eigen::Matrix3d S;
  S << 0.0, -x.z(), x.y(), x.z(), 0.0, -x.x(), -x.y(), x.x(), 0.0;
  return S;
}

Eigen::Isometry3d se3Exp(const Twist& tau, double dt) {
  const Eigen::Vector3d v = tau.head<3>() * dt;
  const Eigen::Vector3d w = tau.tail<3>() * dt;
  const double theta = w.norm();
  const Eigen::Matrix3d W = skew(w);
  const Eigen::Matrix3d W2 = W * W;
  // Rodrigues coefficients, with Taylor series below a small angle to avoid 0/0
  double a, b, c;
  if (theta < 1e-5) {
    const double t2 = theta * theta;
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
    c = 1.0 / 6.0 - t2 / 120.0;
  } else {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / (theta * theta);
    c = (theta - std::sin(theta)) / (theta * theta * theta);
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Matrix3d::Identity() + a * W + b * W2;
  X.translation() = (Eigen::Matrix3d::Identity() + b * W + c * W2) * v;
  return X;
}

Eigen::Vector3d so3Log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

}  // namespace rcmsim::control
