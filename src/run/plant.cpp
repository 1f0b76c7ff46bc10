#include "rcmsim/run/plant.hpp"

#include <cstdio>
#include <limits>

namespace rcmsim::run {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class KinematicWorld final : public Plant {
 public:
  KinematicWorld(const control::ArmModel& arm, control::PlantMode mode, double period,
                 const Eigen::Vector3d& p_WR)
      : plant_(arm, mode), period_(period), p_WR_(p_WR) {}
  void reset(const control::JointVector& q0) override {
    plant_.reset(q0);
    qd_ = control::JointVector::Zero(q0.size());
  }
  control::JointVector q() const override { return plant_.q(); }
  control::JointVector qd() const override { return qd_; }
  sim::StepStatus step(const control::JointVector& qd, const control::Twist& twist_E) override {
    qd_ = qd;
    return plant_.step(qd, twist_E, period_) ? sim::StepStatus::kOk : sim::StepStatus::kNonFinite;
  }
  std::string failure(sim::StepStatus /*status*/, double /*t_s*/) const override {
    return plant_.mode() == control::PlantMode::Pose
               ? "kinematic plant: inverse kinematics did not converge"
               : "kinematic plant: non-finite joint command";
  }
  bool hasTrocar() const override { return false; }
  Eigen::Vector3d trocarCentreWorld() const override { return p_WR_; }
  Eigen::Vector3d incisionNow() const override { return p_WR_; }
  double trocarForce() const override { return kNaN; }
  Eigen::Vector3d trocarForceWorld() const override { return Eigen::Vector3d::Zero(); }
  double trocarDisplacement() const override { return kNaN; }
  bool setBodyWrench(int /*body*/, const Eigen::Matrix<double, 6, 1>& /*f_W*/) override {
    return false;
  }
  std::array<double, 5> trocarJoints() const override { return {kNaN, kNaN, kNaN, kNaN, kNaN}; }

 private:
  control::KinematicPlant plant_;
  double period_;
  Eigen::Vector3d p_WR_;
  control::JointVector qd_;
};

class MujocoWorld final : public Plant {
 public:
  MujocoWorld(sim::MjModelShared model, double period, sim::Integrator integrator,
              const sim::TrocarMotion& motion, int contact_substeps)
      : plant_(std::move(model), period, integrator, contact_substeps), motion_(motion) {}
  void reset(const control::JointVector& q0) override {
    plant_.reset(q0);
    plant_.setTrocarMotion(motion_);
  }
  control::JointVector q() const override { return plant_.q(); }
  control::JointVector qd() const override { return plant_.qd(); }
  sim::StepStatus step(const control::JointVector& qd, const control::Twist& /*twist_E*/) override {
    return plant_.step(qd);
  }
  std::string failure(sim::StepStatus status, double t_s) const override {
    char where[96];
    if (status == sim::StepStatus::kWarning) {
      std::snprintf(where, sizeof where, " in the step from t = %.3f s", t_s);
      return "MuJoCo warning: " + plant_.firstWarning() + where;
    }
    std::snprintf(where, sizeof where, "non-finite simulation state in the step from t = %.3f s",
                  t_s);
    return where;
  }
  bool hasTrocar() const override { return true; }
  Eigen::Vector3d trocarCentreWorld() const override { return plant_.trocarCentreWorld(); }
  Eigen::Vector3d incisionNow() const override { return plant_.p_WIncisionNow(); }
  double trocarForce() const override { return plant_.trocarContactForce(); }
  Eigen::Vector3d trocarForceWorld() const override { return plant_.trocarContactForceWorld(); }
  double trocarDisplacement() const override { return plant_.trocarDisplacement(); }
  bool setBodyWrench(int body, const Eigen::Matrix<double, 6, 1>& f_W) override {
    plant_.setBodyWrench(body, f_W);
    return true;
  }
  std::array<double, 5> trocarJoints() const override { return plant_.trocarJoints(); }
  sim::DynamicPlant* dynamic() override { return &plant_; }

 private:
  sim::DynamicPlant plant_;
  sim::TrocarMotion motion_;
};

}  // namespace

std::unique_ptr<Plant> makeKinematicPlant(const control::ArmModel& arm, control::PlantMode mode,
                                          double period, const Eigen::Vector3d& p_WR) {
  return std::make_unique<KinematicWorld>(arm, mode, period, p_WR);
}

std::unique_ptr<Plant> makeDynamicPlant(sim::MjModelShared model, double period,
                                        sim::Integrator integrator, const sim::TrocarMotion& motion,
                                        int contact_substeps) {
  return std::make_unique<MujocoWorld>(std::move(model), period, integrator, motion,
                                       contact_substeps);
}

}  // namespace rcmsim::run
