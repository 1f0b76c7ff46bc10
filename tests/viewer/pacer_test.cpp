// viewer::Pacer: the control steps due at a wall time, for a speed, after pauses and lags.
#include "rcmsim/viewer/pacer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace rcmsim::viewer {
namespace {

TEST(Pacer, StepsAreDueAtTheWallClockTimesTheSpeed) {
  Pacer p(0.001);
  p.sync(100.0, -0.001);  // at wall 100 s the run is where it should be: before step 0
  EXPECT_EQ(p.due(100.0, -0.001), 0);
  EXPECT_EQ(p.due(100.0105, -0.001), 10);  // steps 0..9, at 0 to 0.009 s
  EXPECT_EQ(p.due(100.0105, 0.009), 0);    // done them
  EXPECT_EQ(p.due(100.0115, 0.009), 1);
  EXPECT_EQ(p.due(99.0, -0.001), 0);       // never negative
  p.setSpeed(4.0);
  p.sync(200.0, 1.0);
  EXPECT_EQ(p.due(200.5, 1.0), 2000);  // 0.5 s wall at 4x: 2 s of 1 ms steps
  p.setSpeed(0.25);
  p.sync(300.0, 1.0);
  EXPECT_EQ(p.due(301.0, 1.0), 250);
  // a step whose time is the target to rounding is due
  p.setSpeed(1.0);
  p.sync(0.1, 0.1);
  EXPECT_EQ(p.due(0.1 + 0.003, 0.1), 3);
}

TEST(Pacer, ALaggingRunOwesTheClockAtMostTheLag) {
  Pacer p(0.001);
  p.sync(0.0, 0.0);
  EXPECT_FALSE(p.limitLag(0.1, 0.0, 0.25));  // 0.1 s behind: kept
  EXPECT_TRUE(p.limitLag(2.0, 0.5, 0.25));   // 1.5 s behind: forgiven to 0.25 s
  EXPECT_EQ(p.due(2.0, 0.5), 250);
  EXPECT_EQ(p.due(3.0, 0.75), 1000);
}

TEST(Pacer, InfiniteSpeedIsAsFastAsItStepsAndBadValuesAreRefused) {
  Pacer p(0.001);
  p.setSpeed(HUGE_VAL);
  p.sync(0.0, 0.0);
  EXPECT_GT(p.due(0.0, 0.0), 1000000000LL);
  EXPECT_FALSE(p.limitLag(100.0, 0.0, 0.25));
  EXPECT_THROW(p.setSpeed(0.0), std::invalid_argument);
  EXPECT_THROW(p.setSpeed(-1.0), std::invalid_argument);
  EXPECT_THROW(p.setSpeed(std::nan("")), std::invalid_argument);
  EXPECT_THROW(Pacer(0.0), std::invalid_argument);
  EXPECT_THROW(Pacer(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace rcmsim::viewer
