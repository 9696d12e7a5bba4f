// velos-gateway between a real velos-server and WebSocket clients (the page's protocol,
// docs/web-protocol.md): what browsers get, who may do what, and bad input from a browser.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <regex>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/support/DomainIds.hpp"
#include "tests/support/LiveGateway.hpp"
#include "tests/support/OpenDeckScene.hpp"
#include "tests/support/WebSocketClient.hpp"

using namespace std::chrono_literals;
using nlohmann::json;
using velos::test::BrowserFrame;
using velos::test::LiveGateway;
using velos::test::LiveGatewayOptions;
using velos::test::WebSocketClient;

namespace {

constexpr const char* kScene = VELOS_SOURCE_DIR "/scenes/ropax-deck5-session";

LiveGatewayOptions session_on(std::uint32_t domain) {
  LiveGatewayOptions o;
  o.scene = kScene;
  o.domain = domain;
  o.server_args = {"--rate", "30"};
  return o;
}

/// Reads until `wanted` holds for a message (text as JSON, or a binary frame); false on timeout.
template <typename Wanted>
bool read_until(WebSocketClient& c, Wanted&& wanted, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    const auto m = c.read(std::max(left, 1ms));
    if (!m) return false;
    if (wanted(*m)) return true;
  }
  return false;
}

json text_of(const velos::test::WsMessage& m) { return m.binary ? json() : json::parse(m.data); }

bool is_type(const velos::test::WsMessage& m, const char* type) { return !m.binary && text_of(m).value("type", "") == type; }

/// The newest frame within `timeout` after draining what waits.
BrowserFrame next_frame(WebSocketClient& c, std::chrono::milliseconds timeout = 5s) {
  BrowserFrame f;
  const bool got = read_until(c, [&](const velos::test::WsMessage& m) {
    if (!m.binary) return false;
    f = velos::test::decode_browser_frame(m.data);
    return true;
  }, timeout);
  if (!got) throw std::runtime_error("no frame within the timeout");
  return f;
}

json joined(WebSocketClient& c) {
  json j;
  const bool ok = read_until(c, [&](const velos::test::WsMessage& m) {
    if (!is_type(m, "joined") && !is_type(m, "join_failed")) return false;
    j = text_of(m);
    return true;
  }, 15s);
  if (!ok) throw std::runtime_error("neither joined nor join_failed within 15 s");
  return j;
}

/// Rows of one column of a query on a recording.
std::vector<std::string> column(const std::filesystem::path& db_file, const std::string& sql) {
  sqlite3* db = nullptr;
  std::vector<std::string> out;
  if (sqlite3_open_v2(db_file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) return out;
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK)
    while (sqlite3_step(s) == SQLITE_ROW) {
      const auto* t = sqlite3_column_text(s, 0);
      out.emplace_back(t ? reinterpret_cast<const char*>(t) : "");
    }
  sqlite3_finalize(s);
  sqlite3_close(db);
  return out;
}

}  // namespace

TEST(Gateway, RefusesEveryRequestWithoutAValidToken) {
  LiveGateway g("gateway-tokens", session_on(velos::test::domain::kGatewayTokens));
  EXPECT_EQ(velos::test::http_get(g.port(), "/api/scene").first, 401u);
  EXPECT_EQ(velos::test::http_get(g.port(), "/api/scene?token=not-an-invitation-token").first, 401u);
  EXPECT_EQ(velos::test::http_get(g.port(), "/api/decks.glb?token=").first, 401u);
  // A near miss is no better than a wild guess.
  std::string near = g.token("designer");
  near.back() = near.back() == '9' ? '8' : '9';
  EXPECT_EQ(velos::test::http_get(g.port(), "/api/scene?token=" + near).first, 401u);
  EXPECT_EQ(velos::test::upgrade_status(g.port(), "/ws?token=" + near), 401u);
  EXPECT_EQ(velos::test::upgrade_status(g.port(), "/ws"), 401u);
  EXPECT_EQ(velos::test::upgrade_status(g.port(), g.ws_target("observer")), 101u);
  EXPECT_THROW(WebSocketClient(g.port(), "/ws?token=" + near), std::runtime_error);
  // Files outside the page are not served.
  EXPECT_EQ(velos::test::http_get(g.port(), "/../CMakeCache.txt").first, 404u);
  EXPECT_EQ(velos::test::http_get(g.port(), "/%2e%2e/CMakeCache.txt").first, 404u);
}

TEST(Gateway, GivesTheSceneAndFramesAsTheServerPublishedThem) {
  LiveGateway g("gateway-relay", session_on(velos::test::domain::kGatewayRelay));
  const auto [status, scene_text] = velos::test::http_get(g.port(), "/api/scene?token=" + g.token("observer"));
  ASSERT_EQ(status, 200u);
  const json scene = json::parse(scene_text);
  EXPECT_EQ(scene["name"], "ropax-deck5-session");
  ASSERT_EQ(scene["doors"].size(), 2u);
  EXPECT_EQ(scene["doors"][0]["name"], "D3");
  EXPECT_EQ(scene["doors"][0]["open"], false);
  EXPECT_EQ(scene["groups"], json::array({"group-A", "group-B"}));
  const auto [glb_status, glb] = velos::test::http_get(g.port(), "/api/decks.glb?token=" + g.token("observer"));
  ASSERT_EQ(glb_status, 200u);
  ASSERT_GT(glb.size(), 1000u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");

  WebSocketClient c(g.port(), g.ws_target("observer"));
  const auto welcome = c.read(5s);
  ASSERT_TRUE(welcome && is_type(*welcome, "welcome"));
  EXPECT_EQ(text_of(*welcome)["role"], "observer");
  EXPECT_EQ(text_of(*welcome)["may"], json::array({"ping"}));
  json groups;
  ASSERT_TRUE(read_until(c, [&](const auto& m) { return is_type(m, "groups") && (groups = text_of(m), true); }, 5s));
  EXPECT_EQ(groups["of_agent"].size(), 16u);  // 8 of group A (index 0), then 8 of group B (1)
  EXPECT_EQ(groups["of_agent"][0], 0);
  EXPECT_EQ(groups["of_agent"][15], 1);
  const json me = joined(c);
  ASSERT_EQ(me["type"], "joined") << me.dump();
  EXPECT_GT(me["participant"].get<int>(), 0);
  EXPECT_EQ(me["avatar"], -1);

  std::vector<BrowserFrame> frames;
  for (int i = 0; i < 20; ++i) frames.push_back(next_frame(c));
  for (std::size_t i = 1; i < frames.size(); ++i) EXPECT_GT(frames[i].tick, frames[i - 1].tick);
  const BrowserFrame& last = frames.back();
  ASSERT_EQ(last.agents.size(), 16u);
  EXPECT_FLOAT_EQ(last.quantum, 0.01f);
  c.send_text(R"({"type":"ping","t":42})");
  json pong;
  ASSERT_TRUE(read_until(c, [&](const auto& m) { return is_type(m, "pong") && (pong = text_of(m), true); }, 5s));
  EXPECT_EQ(pong["t"], 42);

  g.stop_server();
  // Every position within half a quantum of the server's own record of that tick (plus float
  // rounding of the wire's 32-bit positions, under 1e-5 m on a 30 m deck).
  const double tolerance = 0.5 * last.quantum + 1e-5;
  const std::string where = " FROM frames WHERE tick = " + std::to_string(last.tick) + " ORDER BY agent";
  const auto xs = column(g.recording(), "SELECT x" + where), ys = column(g.recording(), "SELECT y" + where),
             ids = column(g.recording(), "SELECT agent" + where);
  ASSERT_EQ(xs.size(), last.agents.size()) << "the recording has no frame of tick " << last.tick;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const auto* a = last.find(static_cast<std::uint32_t>(std::stoul(ids[i])));
    ASSERT_NE(a, nullptr);
    EXPECT_NEAR(a->x, std::stod(xs[i]), tolerance) << "agent " << ids[i];
    EXPECT_NEAR(a->y, std::stod(ys[i]), tolerance) << "agent " << ids[i];
  }
}

TEST(Gateway, EachRoleDoesWhatItMayAndNoMore) {
  LiveGateway g("gateway-roles", session_on(velos::test::domain::kGatewayRoles));
  WebSocketClient observer(g.port(), g.ws_target("observer")), passenger(g.port(), g.ws_target("passenger")),
      crew(g.port(), g.ws_target("crew")), designer(g.port(), g.ws_target("designer"));
  const json o = joined(observer), p = joined(passenger), c = joined(crew), d = joined(designer);
  ASSERT_EQ(p["type"], "joined") << p.dump();
  ASSERT_GE(p["avatar"].get<int>(), 0);
  const auto avatar = static_cast<std::uint32_t>(p["avatar"].get<int>());

  // An observer's control goes no further than the gateway; a passenger may not act as crew.
  observer.send_text(R"({"type":"control","kind":"pause"})");
  json refused;
  ASSERT_TRUE(read_until(observer, [&](const auto& m) { return is_type(m, "refused") && (refused = text_of(m), true); }, 5s));
  EXPECT_EQ(refused["request"], "control");
  passenger.send_text(R"({"type":"crew","action":"open_door","name":"D3"})");
  ASSERT_TRUE(read_until(passenger, [&](const auto& m) { return is_type(m, "refused") && (refused = text_of(m), true); }, 5s));
  EXPECT_EQ(refused["request"], "crew");

  // The passenger walks its avatar towards +x.
  const BrowserFrame before = next_frame(passenger);
  ASSERT_NE(before.find(avatar), nullptr);
  const auto walk_until = std::chrono::steady_clock::now() + 1500ms;
  while (std::chrono::steady_clock::now() < walk_until) {
    passenger.send_text(R"({"type":"move","vx":1.0,"vy":0.0})");
    passenger.read(100ms);
  }
  passenger.send_text(R"({"type":"move","vx":0.0,"vy":0.0})");
  const BrowserFrame after = next_frame(passenger);
  const double dx = after.find(avatar)->x - before.find(avatar)->x, dy = after.find(avatar)->y - before.find(avatar)->y;
  EXPECT_GT(dx, 0.5) << "the avatar did not walk towards +x";
  EXPECT_LT(std::abs(dy), 0.3 * dx);

  // The crew opens the closed door D3; every browser hears of it.
  crew.send_text(R"({"type":"crew","action":"open_door","name":"D3"})");
  ASSERT_TRUE(read_until(observer, [&](const auto& m) {
    return is_type(m, "event") && text_of(m)["kind"] == "door_opened" && text_of(m)["subject"] == "D3";
  }, 5s));

  // Who comes later hears of it too (the page's doors are right from the start).
  WebSocketClient late(g.port(), g.ws_target("observer"));
  EXPECT_TRUE(read_until(late, [&](const auto& m) {
    return is_type(m, "event") && text_of(m)["kind"] == "door_opened" && text_of(m)["subject"] == "D3";
  }, 5s));

  // The designer pauses: the tick stops.
  designer.send_text(R"({"type":"control","kind":"pause"})");
  ASSERT_TRUE(read_until(designer, [&](const auto& m) { return is_type(m, "session") && text_of(m)["status"] == "paused"; }, 5s));
  json s1, s2;
  std::this_thread::sleep_for(200ms);
  designer.send_text(R"({"type":"ping","t":1})");
  ASSERT_TRUE(read_until(designer, [&](const auto& m) { return is_type(m, "pong") && (s1 = text_of(m), true); }, 5s));
  std::this_thread::sleep_for(1s);
  designer.send_text(R"({"type":"ping","t":2})");
  ASSERT_TRUE(read_until(designer, [&](const auto& m) { return is_type(m, "pong") && (s2 = text_of(m), true); }, 5s));
  EXPECT_EQ(s1["tick"], s2["tick"]) << "the tick went on while paused";
  designer.send_text(R"({"type":"control","kind":"resume"})");
  ASSERT_TRUE(read_until(designer, [&](const auto& m) { return is_type(m, "session") && text_of(m)["status"] == "running"; }, 5s));
  // A reset with a new seed makes the crowd again: every browser gets its populations anew.
  designer.send_text(R"({"type":"control","kind":"reset","count":5})");
  json groups;
  ASSERT_TRUE(read_until(observer, [&](const auto& m) { return is_type(m, "groups") && text_of(m)["seed"] == 5 && (groups = text_of(m), true); }, 10s));
  EXPECT_EQ(groups["of_agent"].size(), 16u);

  g.stop_server();
  // The server saw the passenger's moves and the crew's and designer's actions, and nothing of
  // the observer's control (the gateway stopped it).
  const auto p_id = std::to_string(p["participant"].get<int>()), o_id = std::to_string(o["participant"].get<int>());
  EXPECT_FALSE(column(g.recording(), "SELECT summary FROM inputs WHERE topic = 'velos/avatar' AND participant = " + p_id).empty());
  EXPECT_TRUE(column(g.recording(), "SELECT summary FROM inputs WHERE topic != 'velos/join' AND topic != 'velos/leave' AND participant = " + o_id).empty());
  EXPECT_EQ(column(g.recording(), "SELECT subject FROM events WHERE kind = 'door_opened'"), std::vector<std::string>{"D3"});
  EXPECT_EQ(column(g.recording(), "SELECT detail FROM events WHERE kind = 'reset'"), std::vector<std::string>{"seed 5"});
  EXPECT_EQ(column(g.recording(), "SELECT kind FROM events WHERE kind = 'paused'").size(), 1u);
  (void)c;
  (void)d;
}

TEST(Gateway, BadInputClosesThatBrowserWithAReasonAndNothingElse) {
  LiveGateway g("gateway-bad-input", session_on(velos::test::domain::kGatewayBadInput));
  WebSocketClient watcher(g.port(), g.ws_target("observer"));
  ASSERT_EQ(joined(watcher)["type"], "joined");
  struct Case {
    const char* what;
    std::function<void(WebSocketClient&)> send;
    std::uint16_t code;
    std::string reason_starts;
  };
  const std::vector<Case> cases{
      {"not JSON", [](auto& c) { c.send_text("{nope"); }, 1007, "malformed:"},
      {"not an object", [](auto& c) { c.send_text("[1,2,3]"); }, 1007, "malformed:"},
      {"a field of the wrong type", [](auto& c) { c.send_text(R"({"type":"move","vx":"fast","vy":0})"); }, 1007, "malformed:"},
      {"a number out of range", [](auto& c) { c.send_text(R"({"type":"go","x":1e300,"y":0})"); }, 1007, "malformed:"},
      {"an unknown type", [](auto& c) { c.send_text(R"({"type":"teleport"})"); }, 1007, "malformed:"},
      {"binary", [](auto& c) { c.send_binary(std::string(64, '\x01')); }, 1003, "binary messages are not accepted"},
      {"64 KiB", [](auto& c) { c.send_text(std::string(64 * 1024, ' ')); }, 1009, "message too big:"},
      {"a flood", [](auto& c) { for (int i = 0; i < 500; ++i) c.send_text(R"({"type":"ping","t":0})"); }, 1008, "flooding:"},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.what);
    WebSocketClient c(g.port(), g.ws_target("passenger"));
    try {
      k.send(c);
    } catch (const std::exception&) {
      // the gateway may close while a flood is still being written: the close frame tells why
    }
    while (c.read(5s)) {
    }
    EXPECT_EQ(c.close_code(), k.code);
    EXPECT_EQ(c.close_reason().rfind(k.reason_starts, 0), 0u) << c.close_reason();
    // The session and the other browser go on.
    const auto t0 = next_frame(watcher).tick;
    EXPECT_GT(next_frame(watcher).tick, t0);
  }
  EXPECT_TRUE(g.server_alive());
  const auto stopped = g.stop_gateway();
  EXPECT_EQ(stopped.exit_code, 0) << stopped.err;
}

TEST(Gateway, ServesHttpsAndWssWithItsCertificate) {
  const auto dir = velos::test::fresh_dir("gateway-tls");
  const std::string cert = (dir / "cert.pem").string(), key = (dir / "key.pem").string();
  const auto made = velos::test::run_process(
      {"/usr/bin/openssl", "req", "-x509", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes", "-days", "2",
       "-subj", "/CN=127.0.0.1", "-addext", "subjectAltName=IP:127.0.0.1", "-keyout", key, "-out", cert},
      dir, 30s);
  ASSERT_EQ(made.exit_code, 0) << made.err;
  LiveGatewayOptions o = session_on(velos::test::domain::kGatewayTls);
  o.gateway_args = {"--tls-cert", cert, "--tls-key", key};
  LiveGateway g("gateway-tls-live", o);
  const auto [status, body] = velos::test::https_get(g.port(), "/api/scene?token=" + g.token("observer"), cert);
  EXPECT_EQ(status, 200u);
  EXPECT_EQ(json::parse(body)["name"], "ropax-deck5-session");
  EXPECT_EQ(velos::test::https_get(g.port(), "/api/scene?token=wrong-token-0123456789", cert).first, 401u);
  EXPECT_EQ(json::parse(velos::test::wss_first_message(g.port(), g.ws_target("crew"), cert))["type"], "welcome");
  // Plain HTTP on the TLS port gets nothing.
  EXPECT_THROW(velos::test::http_get(g.port(), "/api/scene?token=" + g.token("observer")), std::exception);
}

TEST(Gateway, ReplaysARecordingOnEachBrowsersOwnTimeline) {
  std::filesystem::path recording;
  std::filesystem::path invites;
  {
    LiveGateway live("gateway-replay-source", session_on(velos::test::domain::kGatewayReplay));
    WebSocketClient crew(live.port(), live.ws_target("crew"));
    ASSERT_EQ(joined(crew)["type"], "joined");
    crew.send_text(R"({"type":"crew","action":"open_door","name":"D3"})");
    ASSERT_TRUE(read_until(crew, [&](const auto& m) { return is_type(m, "event") && text_of(m)["kind"] == "door_opened"; }, 5s));
    while (next_frame(crew).sim_time < 3.0) {
    }
    live.stop_server();
    recording = live.recording();  // the files stay when the session ends
    invites = live.dir() / "invites.yaml";
  }
  const auto dir = velos::test::fresh_dir("gateway-replay");
  velos::test::Process gateway({VELOS_GATEWAY, "--recording", recording.string(), "--listen", "127.0.0.1:0", "--invites", invites.string()}, dir);
  const std::uint16_t port = velos::test::wait_until_listening(gateway);
  WebSocketClient c(port, "/ws?token=observer-token-for-the-tests-0123456789");
  const auto welcome = c.read(5s);
  ASSERT_TRUE(welcome && is_type(*welcome, "welcome"));
  const json w = text_of(*welcome);
  EXPECT_EQ(w["replay"], true);
  EXPECT_EQ(w["may"], json::array({"replay", "ping"}));
  const double duration = w["duration"].get<double>();
  EXPECT_GT(duration, 2.9);

  // It plays from the start, and the door opens when it opened.
  const BrowserFrame first = next_frame(c);
  EXPECT_LT(first.sim_time, 1.0);
  c.send_text(R"({"type":"replay","action":"seek","t":1e6})");
  ASSERT_TRUE(read_until(c, [&](const auto& m) { return is_type(m, "event") && text_of(m)["kind"] == "door_opened"; }, 5s));
  // Paused, it stays where it is; seeking back says so, then shows that moment.
  c.send_text(R"({"type":"replay","action":"pause","t":0.5})");
  ASSERT_TRUE(read_until(c, [&](const auto& m) { return is_type(m, "replay_seek"); }, 5s));
  const BrowserFrame at = next_frame(c);
  EXPECT_NEAR(at.sim_time, 0.5, 0.051);
  EXPECT_FALSE(read_until(c, [&](const auto& m) { return m.binary; }, 500ms)) << "frames came while paused";
  // Live inputs mean nothing in a recording.
  WebSocketClient d(port, "/ws?token=designer-token-for-the-tests-0123456789");
  d.send_text(R"({"type":"control","kind":"pause"})");
  json refused;
  ASSERT_TRUE(read_until(d, [&](const auto& m) { return is_type(m, "refused") && (refused = text_of(m), true); }, 5s));
  EXPECT_NE(refused["why"].get<std::string>().find("recording"), std::string::npos);
  gateway.terminate();
  EXPECT_EQ(gateway.wait(20s).exit_code, 0);
}

TEST(Gateway, BadArgumentsAndFilesExitTwoSayingWhere) {
  const auto dir = velos::test::fresh_dir("gateway-cli");
  const auto run = [&](std::vector<std::string> args) {
    args.insert(args.begin(), VELOS_GATEWAY);
    return velos::test::run_process(args, dir, 30s);
  };
  {
    std::ofstream(dir / "bad.yaml") << "invites:\n  - {token: short, name: A, role: crew}\n";
    const auto r = run({"--invites", (dir / "bad.yaml").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("bad.yaml:2:"), std::string::npos) << r.err;
  }
  {
    std::ofstream(dir / "not-a-recording.sqlite") << "hello";
    const auto r = run({"--open", "--recording", (dir / "not-a-recording.sqlite").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("not-a-recording.sqlite"), std::string::npos) << r.err;
  }
  EXPECT_EQ(run({}).exit_code, 2) << "neither --invites nor --open";
  EXPECT_EQ(run({"--open", "--listen", "localhost"}).exit_code, 2);
  EXPECT_EQ(run({"--open", "--tls-cert", (dir / "bad.yaml").string()}).exit_code, 2) << "a certificate without its key";
  const auto help = run({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--invites"), std::string::npos);
}

TEST(Gateway, ASlowBrowserGetsFewerFramesAndSlowsNobody) {
  // 2,000 people: 24 KB frames at 30 a second, more than the sockets hold while a browser stalls.
  const auto dir = velos::test::fresh_dir("gateway-slow-scene");
  LiveGatewayOptions o;
  o.scene = velos::test::write_open_deck_scene(dir, 2000, 30.0).string();
  o.domain = velos::test::domain::kGatewaySlowReader;
  o.server_args = {"--rate", "30"};
  o.record = false;
  LiveGateway g("gateway-slow", o);
  WebSocketClient fast(g.port(), g.ws_target("observer")), slow(g.port(), g.ws_target("passenger"), 64 * 1024);
  ASSERT_TRUE(slow.read(5s));  // its welcome: then it stops reading
  next_frame(fast, 30s);       // the crowd is made and running
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint64_t first = next_frame(fast).tick;
  std::uint64_t frames = 0, last = first;
  while (std::chrono::steady_clock::now() - t0 < 5s) {
    last = next_frame(fast).tick;
    ++frames;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The session kept its pace (30 ticks a second, within 10%), and the reading browser got nearly
  // every tick (best effort over DDS may lose a few).
  EXPECT_NEAR(static_cast<double>(last - first) / seconds, 30.0, 3.0);
  EXPECT_GE(static_cast<double>(frames), 0.85 * static_cast<double>(last - first));
  // The stalled browser catches up with the newest frame within what the sockets held (the
  // gateway's 512 KiB and its own 64 KiB: some 25 frames), not through a backlog of 150.
  std::uint64_t drained = 0;
  const auto drain_until = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < drain_until) {
    const auto msg = slow.read(2s);
    ASSERT_TRUE(msg);
    if (!msg->binary) continue;
    ++drained;
    if (velos::test::decode_browser_frame(msg->data).tick >= last) break;
  }
  EXPECT_LT(drained, 60u);
  const auto stopped = g.stop_gateway();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(stopped.err, m, std::regex(R"(passenger-person (?:left|was still here at the stop) \((\d+) frames sent, (\d+) skipped)")))
      << stopped.err;
  EXPECT_GT(std::stoul(m[2]), 0u) << "the stalled browser was sent every frame: " << m[0];

}

TEST(Gateway, JoinsTheSessionOfItsPartitionOnly) {
  // Two sessions on one domain, kept apart by partitions: the gateway sees and acts in its own.
  const auto dir = velos::test::fresh_dir("gateway-partition-other");
  const std::string domain = std::to_string(velos::test::domain::kGatewayPartition);
  velos::test::Process other({VELOS_SERVER, VELOS_SOURCE_DIR "/scenes/ropax-deck5", "--domain", domain, "--partition", "yard-b"}, dir);
  LiveGatewayOptions o = session_on(velos::test::domain::kGatewayPartition);
  o.server_args.insert(o.server_args.end(), {"--partition", "yard-a"});
  o.gateway_args = {"--partition", "yard-a"};
  LiveGateway g("gateway-partition", o);
  const auto [status, body] = velos::test::http_get(g.port(), "/api/scene?token=" + g.token("observer"));
  ASSERT_EQ(status, 200u);
  EXPECT_EQ(json::parse(body)["name"], "ropax-deck5-session");
  WebSocketClient crew(g.port(), g.ws_target("crew"));
  ASSERT_EQ(joined(crew)["type"], "joined");
  EXPECT_EQ(next_frame(crew).agents.size(), 17u) << "16 people and the crew's avatar, not the other session's crowd";
  crew.send_text(R"({"type":"crew","action":"open_door","name":"D3"})");
  EXPECT_TRUE(read_until(crew, [&](const auto& m) { return is_type(m, "event") && text_of(m)["kind"] == "door_opened"; }, 5s));
}

// A secure session behind the gateway: each browser's participant authenticates with its person's
// invitation, so the server sees that person, with the certificate's role and name; what the
// roles may do is as in an open session.
TEST(Gateway, SeatsBrowsersAsTheirInvitedPeopleInASecureSession) {
  LiveGatewayOptions o = session_on(velos::test::domain::kSecureGateway);
  o.secure = true;
  LiveGateway g("gateway-secure", o);
  WebSocketClient observer(g.port(), g.ws_target("observer")), passenger(g.port(), g.ws_target("passenger")),
      designer(g.port(), g.ws_target("designer"));
  const json p = joined(passenger), d = joined(designer), ob = joined(observer);
  ASSERT_EQ(p["type"], "joined") << p.dump();
  ASSERT_EQ(d["type"], "joined") << d.dump();
  ASSERT_EQ(ob["type"], "joined") << ob.dump();
  observer.send_text(R"({"type":"control","kind":"pause"})");
  ASSERT_TRUE(read_until(observer, [&](const auto& m) { return is_type(m, "refused"); }, 5s));
  designer.send_text(R"({"type":"control","kind":"pause"})");
  ASSERT_TRUE(read_until(designer, [&](const auto& m) { return is_type(m, "session") && text_of(m)["status"] == "paused"; }, 10s));
  g.stop_server();
  // The names are the invitations' (the certificate's), the roles as invited.
  EXPECT_EQ(column(g.recording(), "SELECT detail FROM events WHERE kind = 'joined' ORDER BY seq").size(), 3u);
  const auto names = column(g.recording(), "SELECT detail FROM events WHERE kind = 'joined' AND subject = 'designer'");
  EXPECT_EQ(names, std::vector<std::string>{"designer-person"});
  EXPECT_EQ(column(g.recording(), "SELECT kind FROM events WHERE kind = 'paused'").size(), 1u);
}
