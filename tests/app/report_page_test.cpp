// report.html: written by every run and sweep, self-contained, and rendered by headless Chromium
// (Debian's chromium) into a screenshot that shows the figures. Skipped, saying so, where
// chromium is not installed (tools/install-deps.sh installs it).
#include <gtest/gtest.h>
#include <lodepng.h>

#include <regex>

#include "cli_test_util.hpp"

namespace rcmsim::testing {
namespace {

const std::string kScenarios = std::string(RCMSIM_SCENARIO_DIR) + "/";

bool haveChromium() { return ::access("/usr/bin/chromium", X_OK) == 0; }

struct Shot {
  unsigned w{0}, h{0};
  std::vector<unsigned char> rgba;
  long near(int r, int g, int b, int tol = 30) const {
    long n = 0;
    for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
      n += std::abs(rgba[i] - r) < tol && std::abs(rgba[i + 1] - g) < tol && std::abs(rgba[i + 2] - b) < tol;
    }
    return n;
  }
  long notWhite() const {
    long n = 0;
    for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) n += rgba[i] < 230 || rgba[i + 1] < 230 || rgba[i + 2] < 230;
    return n;
  }
};

Shot screenshot(const std::string& html, const std::string& png, const ScratchDir& scratch, int height) {
  const CommandResult r = runShell("/usr/bin/chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
                                   "--user-data-dir='" + (scratch / "chromium-profile") + "' "
                                   "--window-size=1400," + std::to_string(height) + " --screenshot='" + png +
                                   "' 'file://" + html + "'",
                                   scratch);
  Shot s;
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lodepng::decode(s.rgba, s.w, s.h, png), 0u) << png;
  return s;
}

// the page loads nothing: no scripts, stylesheets, fonts or images from anywhere else
void expectSelfContained(const std::string& page) {
  for (const char* bad : {"<script", "<link", "@import", "src=\"http", "href=\"http"}) {
    EXPECT_EQ(page.find(bad), std::string::npos) << bad;
  }
  // url(#id) points inside the page (SVG clip paths); any other url( would fetch
  EXPECT_FALSE(std::regex_search(page, std::regex("url\\((?!#)"))) << "a url() outside the page";
}

TEST(ReportPage, ARunsReportHoldsItsMetricsFiguresAndScenarioAndRendersInChromium) {
  ScratchDir scratch("report_run");
  const std::string out = scratch / "run";
  const CommandResult r = runShipped("default.yaml", "--quiet", out, scratch);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string page = readFile(out + "/report.html");
  expectSelfContained(page);
  for (const char* s : {"<h2>Metrics</h2>", "RCM error max / RMS", "id=\"fig-errors\"", "id=\"fig-path\"",
                        "id=\"fig-force\"", "Scenario as loaded", "  trocar_filter: 0.025  # s"}) {
    EXPECT_NE(page.find(s), std::string::npos) << s;
  }
  // the scenario record beside it is the same text, and it loads as a scenario
  const std::string yaml = readFile(out + "/scenario.yaml");
  EXPECT_NE(page.find(yaml.substr(yaml.find("name: default"), 200)), std::string::npos);
  const CommandResult v = rcmsim("validate '" + out + "/scenario.yaml'", scratch);
  EXPECT_EQ(v.status, 0) << v.err;
  if (!haveChromium()) GTEST_SKIP() << "/usr/bin/chromium not installed (Debian package chromium): page not rendered";
  const Shot s = screenshot(out + "/report.html", scratch / "shot.png", scratch, 2600);
  ASSERT_EQ(s.w, 1400u);
  std::printf("screenshot %ux%u: %ld non-white pixels, %ld RCM red, %ld path blue\n", s.w, s.h, s.notWhite(),
              s.near(0xc8, 0x1e, 0x1e), s.near(0x1f, 0x4f, 0xd8));
  EXPECT_GT(s.notWhite(), 100000);             // not blank
  EXPECT_GT(s.near(0xc8, 0x1e, 0x1e), 2000);   // the RCM error and force curves
  EXPECT_GT(s.near(0x1f, 0x4f, 0xd8), 2000);   // the task error and displacement curves
  EXPECT_GT(s.near(0x9c, 0xc2, 0xff), 200);    // the reference path
}

TEST(ReportPage, ASweepsReportHoldsTheGridWithStatusesAndTheHeatmaps) {
  ScratchDir scratch("report_sweep");
  const std::string out = scratch / "sweep";
  const CommandResult r = rcmsim("sweep '" + kScenarios + "paper_replication.yaml' --param control.lambda=2,10 "
                                 "--param control.beta=-10,-5 --out '" + out + "' --quiet",
                                 scratch);
  ASSERT_TRUE(r.status == 0 || r.status == 4) << r.err;
  const std::string page = readFile(out + "/report.html");
  expectSelfContained(page);
  EXPECT_NE(page.find("4 points"), std::string::npos);
  EXPECT_NE(page.find("heatmap_rcm_error_max_m.svg"), std::string::npos);
  EXPECT_NE(page.find("<th>control.lambda</th>"), std::string::npos);
  // one table row per point, failed ones marked
  const std::regex row("<tr( class=\"failed\")?><td>[0-3]</td>");
  EXPECT_EQ(std::distance(std::sregex_iterator(page.begin(), page.end(), row), std::sregex_iterator()), 4);
  if (!haveChromium()) GTEST_SKIP() << "/usr/bin/chromium not installed (Debian package chromium): page not rendered";
  const Shot s = screenshot(out + "/report.html", scratch / "shot.png", scratch, 1800);
  EXPECT_GT(s.notWhite(), 100000);
  // the colour map's two ends are on the page
  EXPECT_GT(s.near(0x44, 0x01, 0x54, 40) + s.near(0xfd, 0xe7, 0x25, 40), 1000);
}

}  // namespace
}  // namespace rcmsim::testing
