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
}

}  // namespace
}  // namespace plugtherm::edge
