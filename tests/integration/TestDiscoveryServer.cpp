#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "idl/transport/Participant.hpp"
#include "idl/transport/Topics.hpp"
#include "tests/support/DomainIds.hpp"
#include "tests/support/Process.hpp"
#include "velosPubSubTypes.h"

using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace vt = velos::transport;

namespace {

// UDP ports of the discovery servers, one per test, clear of the ports Fast DDS derives for the
// test domains (7400 + 250 * domain + ...).
constexpr std::uint16_t kServerPort = 11905;
constexpr std::uint16_t kAbsentServerPort = 11906;
constexpr std::uint32_t kDomain = velos::test::domain::kDiscoveryServer;
constexpr std::uint32_t kAbsentDomain = velos::test::domain::kDiscoveryServerAbsent;

using SessionWriter = vt::Writer<velos::SessionInfoPubSubType>;
using SessionReader = vt::Reader<velos::SessionInfoPubSubType>;

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return {};
}

// True if some IPv4 UDP socket of this host is bound to `port` (the server binds 0.0.0.0:port).
bool udp_port_bound(std::uint16_t port) {
  std::ifstream table("/proc/net/udp");
  std::string line;
  std::getline(table, line);  // header
  while (std::getline(table, line)) {
    std::istringstream fields(line);
    std::string slot, local;
    fields >> slot >> local;  // "0100007F:2E83": address and port in hex
    const auto colon = local.find(':');
    if (colon != std::string::npos && std::stoul(local.substr(colon + 1), nullptr, 16) == port)
      return true;
  }
  return false;
}

// Processes whose parent is `parent`.
std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> children;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string text;
    std::getline(stat, text);
    // "pid (comm) state ppid ...": comm may hold spaces and parentheses: read after the last ')'.
    const auto close = text.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(text.substr(close + 1));
    char state = 0;
    pid_t ppid = 0;
    if (rest >> state >> ppid && ppid == parent) children.push_back(std::stoi(name));
  }
  return children;
}

/// `fastdds discovery -i 0 -l 127.0.0.1 -p PORT`, stopped when destroyed.
class DiscoveryServer {
 public:
  DiscoveryServer(const std::string& fastdds, std::uint16_t port, const fs::path& dir)
      : port_(port),
        wrapper_({fastdds, "discovery", "-i", "0", "-l", "127.0.0.1", "-p", std::to_string(port)},
                 dir) {}
  ~DiscoveryServer() { stop(); }
  DiscoveryServer(const DiscoveryServer&) = delete;
  DiscoveryServer& operator=(const DiscoveryServer&) = delete;

  bool wait_listening(std::chrono::milliseconds timeout) const {
    return vt::wait_until([&] { return udp_port_bound(port_); }, timeout);
  }

  // `fastdds` is a Python wrapper that runs fast-discovery-server as its child and passes no
  // signal on: killing the wrapper alone would leave the server running, holding the port. So
  // interrupt the server itself (on SIGINT it shuts down and removes its shared-memory files);
  // the wrapper then ends by itself.
  velos::test::ProcessResult stop() {
    if (stopped_) return result_;
    stopped_ = true;
    std::vector<pid_t> servers;
    vt::wait_until([&] { return !(servers = children_of(wrapper_.pid())).empty(); }, 5s);
    for (const pid_t pid : servers) ::kill(pid, SIGINT);
    result_ = wrapper_.wait(10s);
    if (result_.timed_out)  // the wrapper was killed: its orphans must not outlive the test either
      for (const pid_t pid : servers) ::kill(pid, SIGKILL);
    return result_;
  }

 private:
  std::uint16_t port_;
  velos::test::Process wrapper_;
  bool stopped_{false};
  velos::test::ProcessResult result_;
};

// Both participants live in this process: without this, Fast DDS would hand samples over in
// memory once they match, and the test would not show that data flows over UDP.
void deliver_through_transports_only() {
  eprosima::fastrtps::LibrarySettingsAttributes settings;
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
}

vt::ParticipantOptions client_options(std::uint32_t domain, std::uint16_t port, const char* name) {
  vt::ParticipantOptions o;
  o.domain = domain;
  o.name = name;
  o.discovery_server = "127.0.0.1:" + std::to_string(port);
  return o;
}

double ms_since(std::chrono::steady_clock::time_point start) {
  const auto elapsed = std::chrono::steady_clock::now() - start;
  return std::chrono::duration<double, std::milli>(elapsed).count();
}

}  // namespace

TEST(DiscoveryServerAddress, ParsesHostAndPort) {
  vt::DiscoveryServerAddress a;
  ASSERT_TRUE(vt::parse_discovery_server("192.168.1.10:11811", a));
  EXPECT_EQ(a.ip, (std::array<std::uint8_t, 4>{192, 168, 1, 10}));
  EXPECT_EQ(a.port, 11811);
  ASSERT_TRUE(vt::parse_discovery_server("127.0.0.1:1", a));
  EXPECT_EQ(a.port, 1);
}

TEST(DiscoveryServerAddress, RejectsMalformed) {
  for (const char* bad :
       {"", "127.0.0.1", "127.0.0.1:", ":11811", "localhost:11811", "127.0.0:11811",
        "127.0.0.1.5:11811", "256.0.0.1:11811", "127.0.0.01:11811", "127.0.0.1:0",
        "127.0.0.1:65536", "127.0.0.1:11811x", " 127.0.0.1:11811", "0.0.0.0:11811",
        "239.255.0.1:11811", "[::1]:11811"}) {
    vt::DiscoveryServerAddress a;
    std::string why;
    EXPECT_FALSE(vt::parse_discovery_server(bad, a, &why)) << '"' << bad << '"';
    EXPECT_FALSE(why.empty()) << '"' << bad << '"';
  }
  vt::ParticipantOptions o;
  o.discovery_server = "localhost:11811";
  EXPECT_THROW(vt::Participant{o}, std::invalid_argument);
}

// With the option empty, ROS_DISCOVERY_SERVER is read in its place, and held to the same format
// (one HOST:PORT, not the list Fast DDS would also take).
TEST(DiscoveryServerAddress, EnvironmentIsReadWhenTheOptionIsEmpty) {
  ::setenv("ROS_DISCOVERY_SERVER", "127.0.0.1:11811;127.0.0.1:11812", 1);
  try {
    vt::Participant p{vt::ParticipantOptions{}};
    ADD_FAILURE() << "a malformed ROS_DISCOVERY_SERVER was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ROS_DISCOVERY_SERVER"), std::string::npos) << e.what();
  }
  ::unsetenv("ROS_DISCOVERY_SERVER");
}

// Two clients of a real discovery server match through it and a sample travels between them.
TEST(DiscoveryServer, ClientsMatchThroughTheServer) {
  const std::string fastdds = find_on_path("fastdds");
  ASSERT_FALSE(fastdds.empty()) << "fastdds not found on PATH: install fastdds-tools "
                                   "(tools/install-deps.sh); this test needs the real "
                                   "discovery server";
  ASSERT_FALSE(udp_port_bound(kServerPort)) << "UDP port " << kServerPort << " is already in use";
  deliver_through_transports_only();

  const auto dir = velos::test::fresh_dir("discovery-server");
  DiscoveryServer server(fastdds, kServerPort, dir);
  const auto started = std::chrono::steady_clock::now();
  ASSERT_TRUE(server.wait_listening(10s))
      << "the discovery server did not open UDP port " << kServerPort;
  const double listening_ms = ms_since(started);

  const auto created = std::chrono::steady_clock::now();
  {
    vt::Participant publisher(client_options(kDomain, kServerPort, "ds-pub"));
    vt::Participant subscriber(client_options(kDomain, kServerPort, "ds-sub"));
    SessionWriter writer(publisher, vt::kSessionTopic, vt::writer_qos(vt::kSessionQos));
    SessionReader reader(subscriber, vt::kSessionTopic, vt::reader_qos(vt::kSessionQos));
    ASSERT_TRUE(vt::wait_until([&] { return writer.matched() == 1 && reader.matched() == 1; }, 10s))
        << "writer matched " << writer.matched() << ", reader matched " << reader.matched();
    const double matched_ms = ms_since(created);

    velos::SessionInfo sent;
    sent.scene("discovery-server");
    sent.seed(42);
    sent.agents(7);
    const auto written = std::chrono::steady_clock::now();
    ASSERT_TRUE(writer.write(sent));
    ASSERT_TRUE(reader.wait(5s)) << "matched, but no sample arrived";
    velos::SessionInfo got;
    ASSERT_TRUE(reader.take(got));
    const double sample_ms = ms_since(written);
    EXPECT_EQ(got.scene(), "discovery-server");
    EXPECT_EQ(got.seed(), 42u);
    EXPECT_EQ(got.agents(), 7u);

    std::cout << "[discovery] server listening after " << listening_ms << " ms; matched "
              << matched_ms << " ms after the participants were made; sample in " << sample_ms
              << " ms\n";
    RecordProperty("match_ms", static_cast<int>(matched_ms));
  }

  const auto r = server.stop();
  EXPECT_FALSE(r.timed_out) << "the discovery server did not stop on SIGINT";
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("Server is running"), std::string::npos) << r.out << r.err;
  EXPECT_FALSE(udp_port_bound(kServerPort)) << "the discovery server outlived its wrapper";
}

// Without a server the same clients never find each other: it is their only discovery path.
TEST(DiscoveryServer, ClientsWithoutServerDoNotMatch) {
  ASSERT_FALSE(udp_port_bound(kAbsentServerPort))
      << "UDP port " << kAbsentServerPort << " is in use: a server may be listening there";
  deliver_through_transports_only();

  vt::Participant publisher(client_options(kAbsentDomain, kAbsentServerPort, "ds-lonely-pub"));
  vt::Participant subscriber(client_options(kAbsentDomain, kAbsentServerPort, "ds-lonely-sub"));
  SessionWriter writer(publisher, vt::kSessionTopic, vt::writer_qos(vt::kSessionQos));
  SessionReader reader(subscriber, vt::kSessionTopic, vt::reader_qos(vt::kSessionQos));
  // Host-only participants match in a few ms (outliers to 340 ms), so 2 s without a match means
  // there is no other path.
  EXPECT_FALSE(vt::wait_until([&] { return writer.matched() > 0 || reader.matched() > 0; }, 2s));
}

// A whole session, velos-server and a velos-client in two processes, with the discovery server
// as their only way to find each other (UDPv4 on 127.0.0.1, no multicast, no shared memory).
TEST(DiscoveryServer, SessionRunsThroughTheServer) {
  const std::string fastdds = find_on_path("fastdds");
  ASSERT_FALSE(fastdds.empty()) << "fastdds not found on PATH: install fastdds-tools (tools/install-deps.sh)";
  constexpr std::uint16_t kPort = 11907;
  ASSERT_FALSE(udp_port_bound(kPort)) << "UDP port " << kPort << " is already in use";
  const auto dir = velos::test::fresh_dir("discovery-session");
  DiscoveryServer discovery(fastdds, kPort, dir);
  ASSERT_TRUE(discovery.wait_listening(10s));
  const std::string at = "127.0.0.1:" + std::to_string(kPort);
  const std::string d = std::to_string(velos::test::domain::kDiscoverySession);
  velos::test::Process client({VELOS_CLIENT, "--domain", d, "--discovery-server", at, "--role", "observer", "--name", "far",
                               "--timeout", "60"}, dir);
  velos::test::Process server({VELOS_SERVER, VELOS_SCENE, "--domain", d, "--discovery-server", at, "--speed", "20",
                               "--wait-subscribers", "1", "--wait-timeout", "30"}, dir);
  const auto s = server.wait(90s);
  const auto c = client.wait(90s);
  EXPECT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(c.out.find("\"status\":\"finished\""), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("\"arrived\":20"), std::string::npos) << c.out;
}
