// The renderer's model of the decks: floors under people, on stairs too.
#include <gtest/gtest.h>

#include "render/scene/DeckModel.hpp"

using namespace velos;
using namespace velos::render;

TEST(DeckModel, FloorIsTheDecksOrAlongAStair) {
  DeckModel m;
  m.deck_z = {{1, 0.0}, {2, 3.0}};
  nav::Stair s;
  s.lower_deck = 1;
  s.upper_deck = 2;
  s.lower = Vec2(0, 0);
  s.upper = Vec2(6, 0);
  s.width = 1.2;
  m.stairs.push_back(s);
  EXPECT_DOUBLE_EQ(m.floor_z(1, Vec2(3, 0)), 1.5) << "half way up";
  EXPECT_DOUBLE_EQ(m.floor_z(2, Vec2(4.5, 0.5)), 2.25) << "from either deck's side, within its width";
  EXPECT_DOUBLE_EQ(m.floor_z(1, Vec2(3, 2)), 0.0) << "beside the stair";
  EXPECT_DOUBLE_EQ(m.floor_z(2, Vec2(8, 0)), 3.0) << "past the upper landing";
  EXPECT_DOUBLE_EQ(m.floor_z(9, Vec2(0, 0)), 0.0) << "an unknown deck";
}
