#include "rcmsim/sim/world_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "mujoco_fixture.hpp"
#include "rcmsim/control/trocar_frame.hpp"

namespace rcmsim::sim {
namespace {

using test::MujocoTest;
using test::worldTemplatePath;

std::string writeTempFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

WorldConfig tiltedLongToolConfig() {
  WorldConfig cfg;
  cfg.tool_length = 0.35;
  cfg.tool_radius = 0.004;
  const double tilt = 35.0 * M_PI / 180.0;  // normal tilted 35 deg about world x
  cfg.tissue_normal_W = Eigen::Vector3d(0.0, -std::sin(tilt), std::cos(tilt));
  cfg.incision_W = Eigen::Vector3d(0.5, 0.1, 0.2);
  cfg.trocar_stiffness = 800.0;
  cfg.trocar_normal_stiffness = 2000.0;
  return cfg;
}

Eigen::Matrix3d siteR(const mjData* d, int s) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = d->site_xmat[9 * s + i];
  return R;
}

Eigen::Vector3d siteP(const mjData* d, int s) {
  return Eigen::Vector3d(d->site_xpos[3 * s], d->site_xpos[3 * s + 1], d->site_xpos[3 * s + 2]);
}

class WorldLoaderTest : public MujocoTest {};

TEST_F(WorldLoaderTest, DefaultWorldLoadsWithoutWarning) {
  std::string warning = "not set";
  MjModelPtr m = test::loadWorldWithPanda(worldTemplatePath(), WorldConfig{}, &warning);
  ASSERT_TRUE(m);
  EXPECT_EQ(warning, "");
  EXPECT_EQ(m->nq, 12);  // 7 arm hinges + 3 trocar slides + 2 cannula tilt hinges
  EXPECT_EQ(m->nu, 7);
  EXPECT_EQ(m->opt.integrator, mjINT_IMPLICIT);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001);
  EXPECT_DOUBLE_EQ(m->opt.gravity[2], -9.81);
  EXPECT_EQ(m->vis.global.offwidth, 1920);
  EXPECT_EQ(m->vis.global.offheight, 1080);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, "overview"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, "incision"), 0);
  EXPECT_GE(m->nlight, 1);
  // arm mass: Franka's published link masses (models/franka_fer/inertials: 2.3966 + 2.7907 +
  // 2.5420 + 2.2513 + 2.2037 + 2.2855 + 1.353 + 0.35973 kg), links 0..7, without tool and trocar
  double arm_mass = 0.0;
  for (int i = 0; i <= 7; ++i) {
    arm_mass += m->body_mass[mj_name2id(m.get(), mjOBJ_BODY, ("link" + std::to_string(i)).c_str())];
  }
  EXPECT_NEAR(arm_mass, 16.18253, 1e-9);
  // every arm joint is limited, with the velocity limit as ctrlrange of its servo
  const double qd_max[7] = {2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};
  for (int i = 0; i < 7; ++i) {
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, ("joint" + std::to_string(i + 1)).c_str());
    ASSERT_GE(j, 0);
    EXPECT_TRUE(m->jnt_limited[j]);
    const int a = mj_name2id(m.get(), mjOBJ_ACTUATOR, ("act" + std::to_string(i + 1)).c_str());
    ASSERT_GE(a, 0);
    EXPECT_EQ(m->actuator_trnid[2 * a], j);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a], -qd_max[i]);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], qd_max[i]);
  }
}

TEST_F(WorldLoaderTest, TiltedNormalLongToolLoadsWithoutWarningAndPlacesSites) {
  const WorldConfig cfg = tiltedLongToolConfig();
  std::string warning = "not set";
  MjModelPtr m = test::loadWorldWithPanda(worldTemplatePath(), cfg, &warning);
  ASSERT_TRUE(m);
  EXPECT_EQ(warning, "");
  MjDataPtr d = makeData(m.get());
  mj_resetDataKeyframe(m.get(), d.get(), mj_name2id(m.get(), mjOBJ_KEY, "initial"));
  mj_forward(m.get(), d.get());

  // incision and trocar sites at the incision point, z along the normal (not just the default)
  const Eigen::Vector3d n_W = cfg.tissue_normal_W.normalized();
  for (const char* s : {"incision", "trocar"}) {
    const int id = mj_name2id(m.get(), mjOBJ_SITE, s);
    ASSERT_GE(id, 0) << s;
    EXPECT_LT((siteP(d.get(), id) - cfg.incision_W).norm(), 1e-12) << s;
    EXPECT_LT((siteR(d.get(), id).col(2) - n_W).norm(), 1e-12) << s;
    EXPECT_LT((siteR(d.get(), id) - control::trocarFrameWorld(cfg.incision_W, n_W).linear()).norm(), 1e-12)
        << s;
  }
  // the tool tip is tool_length along the flange +z
  const int f = mj_name2id(m.get(), mjOBJ_SITE, "flange");
  const int t = mj_name2id(m.get(), mjOBJ_SITE, "tool_tip");
  const Eigen::Vector3d p_FT =
      siteR(d.get(), f).transpose() * (siteP(d.get(), t) - siteP(d.get(), f));
  EXPECT_LT((p_FT - Eigen::Vector3d(0, 0, 0.35)).norm(), 1e-12);
  // initial joint angles from the keyframe
  EXPECT_DOUBLE_EQ(d->qpos[3], -2.2);
  // normal stiffness differs from the lateral one
  EXPECT_DOUBLE_EQ(m->jnt_stiffness[mj_name2id(m.get(), mjOBJ_JOINT, "trocar_x")], 800.0);
  EXPECT_DOUBLE_EQ(m->jnt_stiffness[mj_name2id(m.get(), mjOBJ_JOINT, "trocar_z")], 2000.0);
}

TEST_F(WorldLoaderTest, RingGeometryHasTheConfiguredClearance) {
  WorldConfig cfg;
  cfg.trocar_clearance = 0.0007;
  cfg.trocar_ring_segments = 10;
  MjModelPtr m = test::loadWorldWithPanda(worldTemplatePath(), cfg);
  const double r_expected = 0.003 + 0.0007 + 0.002;  // tool radius + clearance + tube radius
  for (int k = 0; k < 10; ++k) {
    const int g = mj_name2id(m.get(), mjOBJ_GEOM, ("trocar_ring_" + std::to_string(k)).c_str());
    ASSERT_GE(g, 0);
    const double r = std::hypot(m->geom_pos[3 * g], m->geom_pos[3 * g + 1]);
    EXPECT_NEAR(r, r_expected, 1e-12);
    EXPECT_NEAR(m->geom_pos[3 * g + 2], 0.0, 1e-15);
    EXPECT_DOUBLE_EQ(m->geom_size[3 * g], 0.002);
  }
  EXPECT_LT(mj_name2id(m.get(), mjOBJ_GEOM, "trocar_ring_10"), 0);
}

TEST_F(WorldLoaderTest, OnlyToolAndRingCanCollide) {
  MjModelPtr m = test::loadWorldWithPanda(worldTemplatePath(), WorldConfig{});
  const int tool = mj_name2id(m.get(), mjOBJ_GEOM, "tool_shaft");
  const int ring0 = mj_name2id(m.get(), mjOBJ_GEOM, "trocar_ring_0");
  int pairs = 0;
  for (int a = 0; a < m->ngeom; ++a) {
    for (int b = a + 1; b < m->ngeom; ++b) {
      const bool can = (m->geom_contype[a] & m->geom_conaffinity[b]) ||
                       (m->geom_contype[b] & m->geom_conaffinity[a]);
      const bool ring_a = a >= ring0 && a < ring0 + 12;
      const bool ring_b = b >= ring0 && b < ring0 + 12;
      const bool wanted = (a == tool && ring_b) || (b == tool && ring_a);
      EXPECT_EQ(can, wanted) << mj_id2name(m.get(), mjOBJ_GEOM, a) << " / "
                             << mj_id2name(m.get(), mjOBJ_GEOM, b);
      pairs += can;
    }
  }
  EXPECT_EQ(pairs, 12);
}

TEST_F(WorldLoaderTest, MissingFileGivesOneLineErrorNamingTheFile) {
  const std::string path = ::testing::TempDir() + "no_such_world.xml";
  for (int which = 0; which < 2; ++which) {
    try {
      if (which == 0) {
        loadModelFromFile(path);
      } else {
        test::loadWorldWithPanda(path, WorldConfig{});
      }
      FAIL() << "expected WorldError";
    } catch (const WorldError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

TEST_F(WorldLoaderTest, MalformedMjcfGivesOneLineErrorNamingTheFile) {
  const std::string bad_xml =
      writeTempFile("malformed.xml", "<mujoco><worldbody><body name=\"a\">\n</mujoco>\n");
  const std::string bad_attr =
      writeTempFile("bad_attribute.xml",
                    "<mujoco>\n<worldbody>\n<geom type=\"sphere\" size=\"0.1\" "
                    "bogus=\"1\"/>\n</worldbody>\n</mujoco>\n");
  for (const std::string& path : {bad_xml, bad_attr}) {
    try {
      loadModelFromFile(path);
      FAIL() << "expected WorldError for " << path;
    } catch (const WorldError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_GT(what.size(), path.size() + 5) << what;
      std::printf("  error: %s\n", what.c_str());
    }
  }
  // same through the VFS path
  try {
    loadModelFromString("<mujoco><worldbody><geom type=\"box\"/></worldbody>", "inline.xml");
    FAIL() << "expected WorldError";
  } catch (const WorldError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("inline.xml: ", 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

TEST_F(WorldLoaderTest, UnknownPlaceholderIsReportedWithLine) {
  try {
    test::generateWorldXmlWithPanda("<mujoco>\n<option timestep=\"${timestep}\"/>\n${no_such_key}\n</mujoco>",
                     "t.xml.in", WorldConfig{});
    FAIL() << "expected WorldError";
  } catch (const WorldError& e) {
    EXPECT_STREQ(e.what(), "t.xml.in: unknown placeholder ${no_such_key} at line 3");
  }
  EXPECT_THROW(test::generateWorldXmlWithPanda("a ${timestep", "t.xml.in", WorldConfig{}), WorldError);
  EXPECT_EQ(test::generateWorldXmlWithPanda("dt=${timestep}", "t", WorldConfig{}), "dt=0.001");
}

TEST_F(WorldLoaderTest, GeneratedWorldHasNoPlaceholderLeft) {
  const std::string xml =
      test::generateWorldXmlWithPanda(readTextFile(worldTemplatePath()), "world", tiltedLongToolConfig());
  EXPECT_EQ(xml.find("${"), std::string::npos);
  EXPECT_NE(xml.find("fromto=\"0 0 0 0 0 0.34999999999999998\""), std::string::npos);
}

TEST_F(WorldLoaderTest, InvalidConfigAndInitialAnglesOutsideLimitsAreRejected) {
  WorldConfig cfg;
  cfg.trocar_stiffness = -3.0;
  EXPECT_THROW(test::loadWorldWithPanda(worldTemplatePath(), cfg), std::invalid_argument);
  cfg = WorldConfig{};
  cfg.q_initial = test::pandaInitialQ();
  cfg.q_initial[3] = 0.5;  // joint4 range is [-3.0718, -0.0698]
  try {
    test::loadWorldWithPanda(worldTemplatePath(), cfg);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("q_initial[3]: 0.5 must be in [-3.0718, -0.0698] rad"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rcmsim::sim
