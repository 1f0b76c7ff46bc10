#include "rcmsim/app/sweep_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <stdexcept>

namespace rcmsim::app {
namespace {

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

TEST(SweepGrid, LinearSpecIncludesBothEnds) {
  const SweepAxis a = parseSweepAxis("control.beta=-20:-1:20");
  EXPECT_EQ(a.key, "control.beta");
  ASSERT_EQ(a.values.size(), 20u);
  EXPECT_EQ(num(a.values.front()), -20.0);
  EXPECT_EQ(num(a.values.back()), -1.0);
  for (std::size_t i = 1; i < a.values.size(); ++i) {
    EXPECT_NEAR(num(a.values[i]) - num(a.values[i - 1]), 1.0, 1e-12);
  }
}

TEST(SweepGrid, LogSpecIsGeometric) {
  const SweepAxis a = parseSweepAxis("trocar.stiffness=100:1000:4log");
  ASSERT_EQ(a.values.size(), 4u);
  const double r = std::cbrt(10.0);
  EXPECT_EQ(num(a.values[0]), 100.0);
  EXPECT_NEAR(num(a.values[1]), 100.0 * r, 1e-9);
  EXPECT_NEAR(num(a.values[2]), 100.0 * r * r, 1e-9);
  EXPECT_EQ(num(a.values[3]), 1000.0);
}

TEST(SweepGrid, ListSpecKeepsTextVerbatim) {
  const SweepAxis a = parseSweepAxis("control.v_tissue=0.001,0.003,0.01");
  EXPECT_EQ(a.values, (std::vector<std::string>{"0.001", "0.003", "0.01"}));
}

TEST(SweepGrid, ValuesRoundTripExactly) {
  const SweepAxis a = parseSweepAxis("x=0.1:0.7:7");
  for (const auto& v : a.values) EXPECT_EQ(formatDouble(num(v)), v);
}

TEST(SweepGrid, MalformedSpecsThrow) {
  EXPECT_THROW(parseSweepAxis("control.beta"), std::invalid_argument);
  EXPECT_THROW(parseSweepAxis("control.beta=1:2"), std::invalid_argument);
  EXPECT_THROW(parseSweepAxis("control.beta=a:2:3"), std::invalid_argument);
  EXPECT_THROW(parseSweepAxis("control.beta=1:2:0"), std::invalid_argument);
  EXPECT_THROW(parseSweepAxis("k=-1:10:3log"), std::invalid_argument);
  EXPECT_THROW(parseSweepAxis("k=1,,2"), std::invalid_argument);
}

TEST(SweepGrid, ProductLastAxisFastest) {
  SweepGrid g({parseSweepAxis("a=1,2"), parseSweepAxis("b=x,y,z")});
  EXPECT_EQ(g.size(), 6);
  EXPECT_EQ(g.pointValues(0), (std::vector<std::string>{"1", "x"}));
  EXPECT_EQ(g.pointValues(2), (std::vector<std::string>{"1", "z"}));
  EXPECT_EQ(g.pointValues(3), (std::vector<std::string>{"2", "x"}));
  EXPECT_THROW(SweepGrid({parseSweepAxis("a=1"), parseSweepAxis("a=2")}), std::invalid_argument);
}

TEST(SweepGrid, ShardsAreDisjointAndCoverTheGrid) {
  for (long long n : {1LL, 3LL, 7LL}) {
    std::set<long long> seen;
    for (long long i = 1; i <= n; ++i) {
      for (long long p : shardPoints(20, i, n)) EXPECT_TRUE(seen.insert(p).second) << p;
    }
    EXPECT_EQ(seen.size(), 20u);
  }
  EXPECT_EQ(parseShard("2/5"), (std::pair<long long, long long>{2, 5}));
  EXPECT_THROW(parseShard("0/5"), std::invalid_argument);
  EXPECT_THROW(parseShard("6/5"), std::invalid_argument);
  EXPECT_THROW(parseShard("x"), std::invalid_argument);
}

}  // namespace
}  // namespace rcmsim::app
