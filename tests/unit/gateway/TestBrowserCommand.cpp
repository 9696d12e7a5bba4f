// What a browser may send: decoded into one command or refused with the reason it is told.
#include <gtest/gtest.h>

#include "server/gateway/BrowserCommand.hpp"

using namespace velos;
using namespace velos::gateway;

TEST(BrowserCommand, DecodesEveryTypeWithItsFields) {
  auto d = decode_command(R"({"type":"move","vx":1.2,"vy":-0.5})");
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_DOUBLE_EQ(std::get<MoveCommand>(d.command).vx, 1.2);
  EXPECT_DOUBLE_EQ(std::get<MoveCommand>(d.command).vy, -0.5);

  d = decode_command(R"({"type":"crew","action":"guide_group","name":"group-A","x0":4,"y0":-1,"deck":5})");
  ASSERT_TRUE(d.ok) << d.error;
  const auto& c = std::get<CrewCommand>(d.command);
  EXPECT_EQ(c.kind, CrewActionKind::CREW_GUIDE_GROUP);
  EXPECT_EQ(c.name, "group-A");
  EXPECT_DOUBLE_EQ(c.x0, 4);
  EXPECT_EQ(c.deck, 5);

  d = decode_command(R"({"type":"control","kind":"sea_state","hs":4.5,"tp":10})");
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(std::get<ControlCommand>(d.command).kind, ControlKind::CONTROL_SEA_STATE);
  EXPECT_DOUBLE_EQ(std::get<ControlCommand>(d.command).a, 4.5);
  EXPECT_DOUBLE_EQ(std::get<ControlCommand>(d.command).b, 10);

  d = decode_command(R"({"type":"control","kind":"speed","factor":2})");
  ASSERT_TRUE(d.ok);
  EXPECT_DOUBLE_EQ(std::get<ControlCommand>(d.command).a, 2);
  d = decode_command(R"({"type":"control","kind":"step"})");
  ASSERT_TRUE(d.ok);
  EXPECT_EQ(std::get<ControlCommand>(d.command).count, 1u);
  d = decode_command(R"({"type":"replay","action":"seek","t":12.5})");
  ASSERT_TRUE(d.ok);
  EXPECT_DOUBLE_EQ(std::get<ReplayCommand>(d.command).t, 12.5);
  d = decode_command(R"({"type":"hazard","zone":"fwd-corridor","state":"slowed","visibility_m":2,"water_depth_m":0.3})");
  ASSERT_TRUE(d.ok) << d.error;
  const auto& h = std::get<HazardCommand>(d.command);
  EXPECT_EQ(h.zone, "fwd-corridor");
  EXPECT_EQ(h.state, HazardState::HAZARD_SLOWED);
  EXPECT_DOUBLE_EQ(h.speed_factor, 1.0) << "absent: 1";
  EXPECT_DOUBLE_EQ(h.visibility_m, 2.0);
  EXPECT_DOUBLE_EQ(h.water_depth_m, 0.3);
  EXPECT_STREQ(command_type(d.command), "hazard");
}

TEST(BrowserCommand, RefusesWhatIsMalformedWithAReason) {
  for (const char* bad : {"", "{", "null", "[]", "42", R"({"vx":1})", R"({"type":7})", R"({"type":"teleport"})",
                          R"({"type":"move","vx":1})", R"({"type":"move","vx":"1","vy":0})", R"({"type":"move","vx":1e9,"vy":0})",
                          R"({"type":"crew","action":"sink_ship"})", R"({"type":"control","kind":"reset"})",
                          R"({"type":"control","kind":"speed","factor":0})", R"({"type":"crew","action":"open_door","name":7})",
                          R"({"type":"hazard","state":"slowed"})", R"({"type":"hazard","zone":"z","state":"burning"})",
                          R"({"type":"hazard","zone":"z","state":"slowed","speed_factor":1.5})",
                          R"({"type":"hazard","zone":"z","state":"slowed","visibility_m":-1})"}) {
    const auto d = decode_command(bad);
    EXPECT_FALSE(d.ok) << bad;
    EXPECT_EQ(d.error.rfind("malformed: ", 0), 0u) << bad << " -> " << d.error;
    EXPECT_LE(d.error.size(), 120u);
  }
  // A close reason has at most 123 bytes: a long unknown name is cut.
  const auto d = decode_command(R"({"type":")" + std::string(5000, 'x') + R"("})");
  EXPECT_FALSE(d.ok);
  EXPECT_LE(d.error.size(), 120u);
}

TEST(BrowserCommand, EachRoleMaySendOnlyItsOwn) {
  const BrowserCommand move = MoveCommand{}, crew = CrewCommand{}, control = ControlCommand{}, ping = PingCommand{},
                       replay = ReplayCommand{};
  EXPECT_TRUE(role_may(Role::ROLE_DESIGNER, control));
  EXPECT_TRUE(role_may(Role::ROLE_DESIGNER, crew));
  EXPECT_FALSE(role_may(Role::ROLE_CREW, control));
  EXPECT_TRUE(role_may(Role::ROLE_CREW, crew));
  EXPECT_TRUE(role_may(Role::ROLE_PASSENGER, move));
  EXPECT_FALSE(role_may(Role::ROLE_PASSENGER, crew));
  EXPECT_FALSE(role_may(Role::ROLE_OBSERVER, move));
  EXPECT_TRUE(role_may(Role::ROLE_OBSERVER, ping));
  EXPECT_FALSE(role_may(Role::ROLE_DESIGNER, replay)) << "a live session has no timeline";
  EXPECT_TRUE(role_may(Role::ROLE_OBSERVER, replay, true));
  EXPECT_FALSE(role_may(Role::ROLE_DESIGNER, control, true)) << "a recording cannot be changed";
  const BrowserCommand hazard = HazardCommand{};
  EXPECT_TRUE(role_may(Role::ROLE_DESIGNER, hazard));
  EXPECT_FALSE(role_may(Role::ROLE_CREW, hazard)) << "a crew member cannot set a fire";
  EXPECT_FALSE(role_may(Role::ROLE_DESIGNER, hazard, true));
}
