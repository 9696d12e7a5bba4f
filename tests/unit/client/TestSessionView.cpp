#include <gtest/gtest.h>

#include "client/session/SessionView.hpp"
#include "idl/transport/Topics.hpp"
#include "tests/support/DomainIds.hpp"

using namespace velos;

// In one process, over shared memory: a SessionView sees the session state and the newest frame
// that a writer publishes, and knows when the session has finished.
TEST(SessionView, SeesSessionAndNewestFrame) {
  transport::ParticipantOptions po;
  po.domain = test::domain::kSessionViewUnit;
  transport::Participant server(po);
  transport::Participant client(po);
  transport::Writer<SessionInfoPubSubType> session(server, transport::kSessionTopic, transport::kSessionQos);
  transport::Writer<AgentFramePubSubType> frames(server, transport::kAgentsTopic, transport::kStreamQos);
  client::SessionView view(client);
  // Both sides must have matched: a best-effort sample reaches only a reader that knows its writer.
  ASSERT_TRUE(transport::wait_until([&] { return frames.matched() == 1 && session.matched() == 1 &&
                                                 view.frame_publishers() == 1 && view.servers() == 1; },
                              std::chrono::seconds(5)));

  SessionInfo info;
  info.scene("box");
  info.status(SessionStatus::SESSION_RUNNING);
  ASSERT_TRUE(session.write(info));
  AgentFrame f;
  f.chunks(1);
  f.total(3);
  f.agents().resize(3);
  for (std::uint64_t tick = 1; tick <= 3; ++tick) {
    f.tick(tick);
    ASSERT_TRUE(frames.write(f));
  }
  ASSERT_TRUE(transport::wait_until([&] { view.poll(); return view.frame() && view.frame()->tick == 3; },
                              std::chrono::seconds(5)));
  ASSERT_TRUE(view.session());
  EXPECT_EQ(view.session()->scene(), "box");
  EXPECT_FALSE(view.finished());

  info.status(SessionStatus::SESSION_FINISHED);
  ASSERT_TRUE(session.write(info));
  EXPECT_TRUE(transport::wait_until([&] { view.poll(); return view.finished(); }, std::chrono::seconds(5)));
}
