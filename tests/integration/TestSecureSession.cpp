#include <gtest/gtest.h>

#include <cstring>

#include "client/session/SessionClient.hpp"
#include "idl/transport/Invitation.hpp"
#include "server/recorder/SessionRecording.hpp"
#include "tests/support/DomainIds.hpp"
#include "tests/support/PollUntil.hpp"
#include "tests/support/Process.hpp"
#include "tests/support/WireTap.hpp"

// Secure sessions (DDS Security), as a user makes them: tools/velos-invite writes the session's
// CA and invitations, velos-server --secure runs in its own process, the clients here use the
// client library with one invitation each. Real Fast DDS security plugins, this host only.

using namespace std::chrono_literals;
using namespace velos;
using velos::test::poll_until;
using velos::test::Process;
namespace fs = std::filesystem;

namespace {

const std::string kScene = VELOS_SOURCE_DIR "/scenes/ropax-deck5-session";
const std::string kInvite = VELOS_SOURCE_DIR "/tools/velos-invite";

void invite(const std::vector<std::string>& args, const fs::path& work) {
  std::vector<std::string> argv{kInvite};
  argv.insert(argv.end(), args.begin(), args.end());
  const auto r = velos::test::run_process(argv, work, 60s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

/// A session folder with the people named, each "name:role".
fs::path make_session(const fs::path& work, const std::string& name, const std::vector<std::string>& people) {
  const fs::path dir = work / name;
  invite({"init", dir.string(), "--session", name}, work);
  for (const auto& p : people) {
    const auto colon = p.find(':');
    invite({"add", dir.string(), p.substr(0, colon), p.substr(colon + 1)}, work);
  }
  return dir;
}

transport::ParticipantOptions as(const fs::path& invitation, std::uint32_t domain,
                                 transport::Transport t = transport::Transport::SharedMemory) {
  transport::ParticipantOptions po;
  po.domain = domain;
  po.name = invitation.filename().string();
  po.transport = t;
  po.security = transport::load_invitation(invitation).files;
  return po;
}


Process secure_server(const fs::path& session, std::uint32_t domain, const fs::path& work,
                      std::vector<std::string> more = {}) {
  std::vector<std::string> argv{VELOS_SERVER, kScene, "--domain", std::to_string(domain), "--secure", session.string(),
                                "--client-timeout", "30"};
  argv.insert(argv.end(), more.begin(), more.end());
  return Process(argv, work);
}

/// No SessionInfo reaches `p` within `wait`: it does not even match the server's writer.
bool hears_nothing(transport::Participant& p, std::chrono::milliseconds wait) {
  transport::Reader<SessionInfoPubSubType> info(p, transport::kSessionTopic, transport::kSessionQos);
  SessionInfo s;
  const bool heard = transport::wait_until([&] { return info.matched() > 0 || info.take(s); }, wait);
  return !heard;
}

}  // namespace

// A participant whose certificate comes from another session's CA is refused at authentication:
// it discovers nothing and gets no frame, while the session goes on for those invited.
TEST(SecureSession, ForeignCertificateIsNotDiscovered) {
  const auto work = velos::test::fresh_dir("secure-foreign");
  const auto ours = make_session(work, "ours", {"alice:designer"});
  const auto theirs = make_session(work, "theirs", {"mallory:designer"});
  const auto domain = velos::test::domain::kSecureForeignCa;
  Process server = secure_server(ours, domain, work);
  // Our own invitee is in: the server runs and publishes.
  transport::Participant alice(as(ours / "people" / "alice", domain));
  client::SessionClient a(alice);
  ASSERT_TRUE(a.join("alice", Role::ROLE_DESIGNER, 20s)) << a.failure();
  transport::Participant mallory(as(theirs / "people" / "mallory", domain));
  client::SessionView view(mallory);
  EXPECT_FALSE(transport::wait_until([&] { view.poll(); return view.session().has_value() || view.frame().has_value(); }, 4s));
  EXPECT_EQ(view.servers(), 0);  // not even matched
  // Which side logs the refusal depends on which one starts the handshake: not asserted.
  ASSERT_TRUE(a.control(ControlKind::CONTROL_STOP));
  EXPECT_EQ(server.wait(20s).exit_code, 0);
}

// A participant without security gets nothing from a secure session.
TEST(SecureSession, UnauthenticatedParticipantGetsNothing) {
  const auto work = velos::test::fresh_dir("secure-plain");
  const auto session = make_session(work, "plain", {});
  const auto domain = velos::test::domain::kSecureUnauthenticated;
  Process server = secure_server(session, domain, work);
  transport::ParticipantOptions po;
  po.domain = domain;
  po.name = "eavesdropper";
  transport::Participant plain(po);
  EXPECT_TRUE(hears_nothing(plain, 4s));
  server.terminate();
  EXPECT_EQ(server.wait(20s).exit_code, 0);
}

// What each role may do is enforced twice: by access control (an observer's participant cannot
// even make a SessionControl writer, so the server never sees one), and by the server (a join as
// designer from an observer's certificate is refused). A designer runs the session.
TEST(SecureSession, RolesFollowTheCertificate) {
  const auto work = velos::test::fresh_dir("secure-roles");
  const auto session = make_session(work, "roles", {"dana:designer", "olaf:observer"});
  const auto domain = velos::test::domain::kSecureRoles;
  const fs::path recording = work / "session.sqlite";
  Process server = secure_server(session, domain, work, {"--record", recording.string()});
  transport::Participant designer(as(session / "people" / "dana", domain)), observer(as(session / "people" / "olaf", domain));
  client::SessionClient boss(designer);
  ASSERT_TRUE(boss.join("whoever", Role::ROLE_DESIGNER, 20s)) << boss.failure();
  // The name is the invitation's, not the one the client chose.
  ASSERT_TRUE(boss.view().session());
  bool named = false;
  for (const auto& p : boss.view().session()->participants()) named |= p.id() == boss.participant_id() && p.name() == "dana";
  EXPECT_TRUE(named);

  EXPECT_THROW(transport::Writer<SessionControlPubSubType>(observer, transport::kControlTopic, transport::kInputWriterQos),
               std::runtime_error);
  // A join that claims more than the certificate grants.
  std::string why;
  auto seen = boss.view().on_event;
  boss.view().on_event = [&](const Event& e) {
    if (e.kind() == EventKind::EVENT_REJECTED && e.client() == "olaf-as-designer") why = e.detail();
    seen(e);
  };
  {
    transport::Writer<JoinPubSubType> join(observer, transport::kJoinTopic, transport::kJoinWriterQos);
    Join j;
    j.client("olaf-as-designer");
    j.name("olaf");
    j.role(Role::ROLE_DESIGNER);
    ASSERT_TRUE(join.write(j));
    ASSERT_TRUE(poll_until(boss, [&] { return !why.empty(); }, 10s));
    EXPECT_NE(why.find("grants the role observer, not designer"), std::string::npos) << why;
  }
  // As an observer, olaf is in.
  client::SessionClient watcher(observer);
  ASSERT_TRUE(watcher.join("olaf", Role::ROLE_OBSERVER, 20s)) << watcher.failure();
  EXPECT_FALSE(watcher.control(ControlKind::CONTROL_PAUSE));

  ASSERT_TRUE(boss.control(ControlKind::CONTROL_PAUSE));
  EXPECT_TRUE(poll_until(boss, [&] { return boss.view().session() && boss.view().session()->status() == SessionStatus::SESSION_PAUSED; }, 10s));
  ASSERT_TRUE(boss.control(ControlKind::CONTROL_STOP));
  EXPECT_EQ(server.wait(20s).exit_code, 0);

  const server::SessionReader rec(recording);
  int controls = 0, from_olaf = 0;
  for (const auto& in : rec.inputs()) {
    controls += in.topic == "velos/control";
    if (in.input && std::holds_alternative<Join>(*in.input) && std::get<Join>(*in.input).client() == "olaf-as-designer") ++from_olaf;
  }
  EXPECT_EQ(controls, 2);  // the designer's pause and stop, nothing else
  EXPECT_EQ(from_olaf, 0);  // refused before it was applied: not an input of the session
}

// Revoked: the running server refuses the person's joins, even from one who kept the old
// revocation list; and the person's own new list stops their participant from starting at all.
TEST(SecureSession, RevokedPersonCannotJoinAgain) {
  const auto work = velos::test::fresh_dir("secure-revoked");
  const auto session = make_session(work, "revoked", {"dana:designer", "pete:passenger"});
  const auto domain = velos::test::domain::kSecureRevoked;
  Process server = secure_server(session, domain, work);
  const fs::path kept = work / "pete-kept";
  fs::copy(session / "people" / "pete", kept);  // what pete has at home, before the revocation
  transport::Participant designer(as(session / "people" / "dana", domain));
  client::SessionClient boss(designer);
  ASSERT_TRUE(boss.join("dana", Role::ROLE_DESIGNER, 20s)) << boss.failure();
  {
    transport::Participant p(as(kept, domain));
    client::SessionClient pete(p);
    ASSERT_TRUE(pete.join("pete", Role::ROLE_PASSENGER, 20s)) << pete.failure();
    pete.leave();
  }
  invite({"revoke", session.string(), "pete"}, work);
  {
    transport::Participant p(as(kept, domain));
    client::SessionClient pete(p);
    EXPECT_FALSE(pete.join("pete", Role::ROLE_PASSENGER, 10s));
    EXPECT_NE(pete.failure().find("revoked"), std::string::npos) << pete.failure();
  }
  EXPECT_THROW(transport::Participant(as(session / "people" / "pete", domain)), std::runtime_error);
  ASSERT_TRUE(boss.control(ControlKind::CONTROL_STOP));
  EXPECT_EQ(server.wait(20s).exit_code, 0);
}

namespace {

struct WireSample {
  std::string name;
  std::vector<std::string> positions;  // x and y of an agent as they travel in CDR (two floats)
};

/// Joins a server on UDP loopback through a wire tap and returns what was seen and what to look
/// for in it: the joiner's name and the positions of the agents in a frame it received.
WireSample watch_the_wire(const std::vector<std::string>& server_args, const transport::ParticipantOptions& options,
                          test::WireTap& tap, const fs::path& work, Role role, const std::string& name) {
  Process server(server_args, work);
  transport::ParticipantOptions po = options;
  po.transport = transport::Transport::Localhost;
  po.wrap_udp = tap.wrapper();
  transport::Participant p(po);
  client::SessionClient c(p);
  WireSample out{name, {}};
  EXPECT_TRUE(c.join(name, role, 20s)) << c.failure();
  EXPECT_TRUE(poll_until(c, [&] { return c.view().frame() && c.view().frame()->tick > 20; }, 20s));
  if (c.view().frame())
    for (const auto& a : c.view().frame()->agents) {
      if (out.positions.size() >= 12) break;
      char bytes[8];
      const float x = a.x(), y = a.y();
      std::memcpy(bytes, &x, 4);
      std::memcpy(bytes + 4, &y, 4);
      out.positions.emplace_back(bytes, 8);
    }
  c.leave();
  server.terminate();
  EXPECT_EQ(server.wait(20s).exit_code, 0);
  return out;
}

int found(const test::WireTap& tap, const WireSample& s) {
  int n = 0;
  for (const auto& p : s.positions) n += tap.contains(p);
  return n;
}

}  // namespace

// What a secure session puts on loopback UDP is ciphertext: neither a participant's name nor any
// agent's position appears in it. The same session without security shows both: the check can fail.
TEST(SecureSession, NothingInClearOnTheWire) {
  const auto work = velos::test::fresh_dir("secure-wire");
  const auto session = make_session(work, "wire", {"zebedee-quist:passenger"});
  test::WireTap secure_tap, plain_tap;
  const WireSample secure = watch_the_wire(
      {VELOS_SERVER, kScene, "--domain", std::to_string(velos::test::domain::kSecureOnTheWire), "--transport", "udp-localhost",
       "--secure", session.string(), "--client-timeout", "30"},
      as(session / "people" / "zebedee-quist", velos::test::domain::kSecureOnTheWire), secure_tap, work,
      Role::ROLE_PASSENGER, "zebedee-quist");
  transport::ParticipantOptions plain;
  plain.domain = velos::test::domain::kPlainOnTheWire;
  const WireSample clear = watch_the_wire({VELOS_SERVER, kScene, "--domain", std::to_string(plain.domain), "--transport",
                                           "udp-localhost", "--client-timeout", "30"},
                                          plain, plain_tap, work, Role::ROLE_PASSENGER, "zebedee-quist");
  ASSERT_EQ(secure.positions.size(), 12u);
  ASSERT_EQ(clear.positions.size(), 12u);
  EXPECT_GT(secure_tap.messages(), 50u);
  // Without security: the name and every position are there to read.
  EXPECT_TRUE(plain_tap.contains(clear.name));
  EXPECT_EQ(found(plain_tap, clear), 12);
  // With it: none of them.
  EXPECT_FALSE(secure_tap.contains(secure.name));
  EXPECT_FALSE(secure_tap.contains("zebedee"));
  EXPECT_EQ(found(secure_tap, secure), 0);
}
