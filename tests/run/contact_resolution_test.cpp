// The shaft wedged in the trocar ring, resolved in time: physics.contact_substeps splits the
// physics steps at the ring, and the ring's force converges as the steps shrink. At one 1 ms
// step per period (contact_substeps 1) the wedge is not resolved: its two contacts take turns
// and the peak force comes out several times the converged one.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "rcmsim/run/simulation.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"
#include "simulation_support.hpp"

namespace rcmsim::run {
namespace {

struct RingFigures {
  double force_max_n{0.0};
  double force_mean_n{0.0};
};

// default.yaml to 23.5 s: the insertion wedges the shaft in the ring from about 16.8 s to 23 s
// (the path tilts the tool up to 29 degrees off the normal, the ring lets it tilt 14 freely)
RingFigures wedged(int contact_substeps) {
  const scenario::Scenario s = scenario::loadScenario(
      std::string(RCMSIM_SCENARIO_DIR) + "/default.yaml",
      {{"expect", "{}"}, {"physics.contact_substeps", std::to_string(contact_substeps)}});
  Simulation sim(s, RCMSIM_MODEL_DIR);
  sim.setMaxSimTime(23.5);
  const test::Episode e = test::runEpisode(sim);
  return {e.m.trocar_force_n.max(), e.m.trocar_force_n.mean()};
}

TEST(ContactResolution, TheRingForceOfAWedgedShaftConvergesAsThePhysicsStepsAtTheRingShrink) {
  const RingFigures off = wedged(1), standard = wedged(2), fine = wedged(16);
  std::printf("  peak (mean) ring force: 1 step %.4g (%.3g) N, 2 steps %.4g (%.3g) N,"
              " 16 steps %.4g (%.3g) N\n",
              off.force_max_n, off.force_mean_n, standard.force_max_n, standard.force_mean_n,
              fine.force_max_n, fine.force_mean_n);
  ASSERT_GT(fine.force_max_n, 0.005);  // the shaft does press the ring
  // unresolved, the peak is several times the converged one (6x); at the default, 2 steps, it
  // is at most 3.5x, and the force converges from above (the default overstates it)
  EXPECT_GT(off.force_max_n, 5.0 * fine.force_max_n);
  EXPECT_LT(standard.force_max_n, 3.5 * fine.force_max_n);
  EXPECT_LT(fine.force_max_n, standard.force_max_n);
  EXPECT_LT(standard.force_max_n, off.force_max_n);
}

TEST(ContactResolution, ContactSubstepsOutsideOneToSixtyFourAreRefusedWithTheKey) {
  for (const char* bad : {"0", "65", "2.5"}) {
    try {
      scenario::loadScenario(std::string(RCMSIM_SCENARIO_DIR) + "/default.yaml",
                             {{"physics.contact_substeps", bad}});
      ADD_FAILURE() << "physics.contact_substeps: " << bad << " was accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("physics.contact_substeps"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace rcmsim::run
