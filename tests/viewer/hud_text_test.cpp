// viewer::formatHud: every value of the HUD on its line, what does not apply as "-".
#include "rcmsim/viewer/hud_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace rcmsim::viewer {
namespace {

std::vector<std::string> lines(const char* text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

TEST(HudText, EachLabelHasItsValue) {
  HudValues v;
  v.state = "running";
  v.t_s = 12.3456;
  v.t_end_s = 60.0;
  v.phase = "insertion";
  v.rcm_error_m = 12.5e-6;
  v.path_error_m = 2.5e-3;
  v.trocar_force_n = 0.25;
  v.speed_scale = 0.75;
  v.velocity_ratio = 0.5;
  v.acceleration_ratio = 0.875;
  v.jerk_ratio = 1.25;
  v.limited_steps = 42;
  v.perturbation_n = 3.5;
  v.perturbations = 2;
  v.speed = 4.0;
  v.realtime_factor = 0.98;
  v.selected = "link4";
  char labels[512], values[1024];
  formatHud(v, labels, sizeof labels, values, sizeof values);
  const auto l = lines(labels), x = lines(values);
  ASSERT_EQ(l.size(), x.size());
  const auto value = [&](const std::string& label) {
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (l[i] == label) return x[i];
    }
    return std::string("<no label ") + label + ">";
  };
  EXPECT_EQ(value("time"), "12.346 / 60.000 s");
  EXPECT_EQ(value("phase"), "insertion");
  EXPECT_EQ(value("RCM error"), "12.5 um");
  EXPECT_EQ(value("path error"), "2.500 mm");
  EXPECT_EQ(value("trocar force"), "0.250 N");
  EXPECT_EQ(value("speed_scale"), "0.750");
  EXPECT_EQ(value("cmd vel/acc/jerk"), "0.50 / 0.88 / 1.25");
  EXPECT_EQ(value("limited steps"), "42");
  EXPECT_EQ(value("push"), "3.50 N (2 so far)");
  EXPECT_EQ(value("speed"), "4x");
  EXPECT_EQ(value("rate"), "0.98x real time");
  EXPECT_EQ(value("selected"), "link4");
  EXPECT_EQ(value("clearance"), "<no label clearance>");  // no patient: no line
  v.clearance_m = 0.04186;
  formatHud(v, labels, sizeof labels, values, sizeof values);
  {
    const auto lc = lines(labels), xc = lines(values);
    ASSERT_EQ(lc.size(), xc.size());
    EXPECT_EQ(lc.back(), "clearance");
    EXPECT_EQ(xc.back(), "41.9 mm");
  }
  v.clearance_m = std::nan("");

  // what does not apply: "-"
  v.path_error_m = std::nan("");
  v.trocar_force_n = std::nan("");
  v.acceleration_ratio = std::nan("");
  v.realtime_factor = std::nan("");
  v.speed = HUGE_VAL;
  v.selected = "";
  v.perturbations = -1;
  formatHud(v, labels, sizeof labels, values, sizeof values);
  const auto y = lines(values);
  EXPECT_EQ(y[4], "-");
  EXPECT_EQ(y[5], "- (kinematic)");
  EXPECT_EQ(y[7], "0.50 / - / 1.25");
  EXPECT_EQ(y[9], "3.50 N");
  EXPECT_EQ(y[10], "max");
  EXPECT_EQ(y[11], "-");
  EXPECT_EQ(y[12], "-");
}

TEST(HudText, TheHelpListsEveryKeyOfItsMode) {
  for (bool replay : {false, true}) {
    const auto l = lines(helpLabels(replay)), v = lines(helpValues(replay));
    EXPECT_EQ(l.size(), v.size()) << replay;
    const std::string all = helpLabels(replay);
    for (const char* key : {"space", "+ / -", "c", "f", "t", "h", "s", "close window"}) {
      EXPECT_NE(all.find(key), std::string::npos) << key;
    }
    EXPECT_EQ(all.find("ctrl+drag") != std::string::npos, !replay);
    EXPECT_EQ(all.find("time bar") != std::string::npos, replay);
  }
}

}  // namespace
}  // namespace rcmsim::viewer
