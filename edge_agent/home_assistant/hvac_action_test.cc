#include "edge_agent/home_assistant/hvac_action.h"

#include <cmath>
#include <gtest/gtest.h>

namespace plugtherm::edge {
namespace {

TEST(HvacAction, FollowsTheCommandAndTheRoom) {
  SetpointCommand heat{21, true};
  EXPECT_STREQ(HvacAction(heat, 20.4), "heating");
  EXPECT_STREQ(HvacAction(heat, 21.0), "idle");
  EXPECT_STREQ(HvacAction(heat, std::nan("")), "idle");
  SetpointCommand cool{25, true};
  cool.cooling = true;
  EXPECT_STREQ(HvacAction(cool, 26), "cooling");
  EXPECT_STREQ(HvacAction(cool, 24), "idle");
  EXPECT_STREQ(HvacAction({21, false}, 15), "off");
  // The device's own word wins over the room's.
  EXPECT_STREQ(HvacAction(heat, 22, true), "heating");
  EXPECT_STREQ(HvacAction(heat, 18, false), "idle");
  EXPECT_STREQ(HvacAction({21, false}, 15, false), "off");
  EXPECT_STREQ(HvacAction({21, false}, 15, true), "heating");  // it says it runs: it does
}

}  // namespace
}  // namespace plugtherm::edge
