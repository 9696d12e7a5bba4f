#include "tests/support/LiveGateway.hpp"

#include <signal.h>

#include <cstring>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <thread>

namespace velos::test {

namespace {

constexpr const char* kRoles[] = {"designer", "crew", "passenger", "observer"};

template <typename T>
T get(const std::string& d, std::size_t at) {
  T v;
  std::memcpy(&v, d.data() + at, sizeof v);
  return v;
}

}  // namespace

const BrowserFrame::Agent* BrowserFrame::find(std::uint32_t id) const {
  for (const auto& a : agents)
    if (a.id == id) return &a;
  return nullptr;
}

BrowserFrame decode_browser_frame(const std::string& d) {
  if (d.size() < 48 || get<std::uint32_t>(d, 0) != 0x31524656) throw std::runtime_error("not a VFR1 frame");
  const std::uint32_t n = get<std::uint32_t>(d, 4);
  if (d.size() != 48 + 12 * static_cast<std::size_t>(n)) throw std::runtime_error("a frame of the wrong size");
  BrowserFrame f;
  f.tick = static_cast<std::uint64_t>(get<double>(d, 8));
  f.sim_time = get<double>(d, 16);
  f.server_ms = get<double>(d, 24);
  const float ox = get<float>(d, 32), oy = get<float>(d, 36);
  f.quantum = get<float>(d, 40);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::size_t at = 48 + 12 * static_cast<std::size_t>(i);
    f.agents.push_back({get<std::uint32_t>(d, at), ox + get<std::int16_t>(d, at + 4) * static_cast<double>(f.quantum),
                        oy + get<std::int16_t>(d, at + 6) * static_cast<double>(f.quantum), get<std::uint8_t>(d, at + 8),
                        get<std::uint8_t>(d, at + 9), get<std::uint8_t>(d, at + 10), get<std::uint8_t>(d, at + 11)});
  }
  return f;
}

LiveGateway::LiveGateway(const std::string& name, const LiveGatewayOptions& o) : dir_(fresh_dir(name)) {
  recording_ = dir_ / "session.sqlite";
  {
    std::ofstream invites(dir_ / "invites.yaml");
    invites << "invites:\n";
    for (const char* role : kRoles) invites << "  - {token: " << token(role) << ", name: " << role << "-person, role: " << role << "}\n";
  }
  std::vector<std::string> secure;
  if (o.secure) {
    const std::string session = (dir_ / "session").string(), invite = VELOS_SOURCE_DIR "/tools/velos-invite";
    auto run = [&](std::vector<std::string> argv) {
      const auto r = run_process(argv, dir_, std::chrono::seconds(60));
      if (r.exit_code != 0) throw std::runtime_error("velos-invite failed: " + r.err);
    };
    run({invite, "init", session});
    for (const char* role : kRoles) run({invite, "add", session, std::string(role) + "-person", role});
    secure = {"--secure", session};
  }
  std::vector<std::string> server{VELOS_SERVER, o.scene, "--domain", std::to_string(o.domain)};
  server.insert(server.end(), secure.begin(), secure.end());
  if (o.record) server.insert(server.end(), {"--record", recording_.string()});
  server.insert(server.end(), o.server_args.begin(), o.server_args.end());
  server_ = std::make_unique<Process>(server, dir_);
  std::vector<std::string> gateway{VELOS_GATEWAY, "--domain", std::to_string(o.domain), "--listen", "127.0.0.1:0",
                                   "--invites", (dir_ / "invites.yaml").string(), "--wait", "30"};
  gateway.insert(gateway.end(), secure.begin(), secure.end());
  gateway.insert(gateway.end(), o.gateway_args.begin(), o.gateway_args.end());
  gateway_ = std::make_unique<Process>(gateway, dir_);
  port_ = wait_until_listening(*gateway_);
}

std::uint16_t wait_until_listening(const Process& gateway) {
  const std::regex listening(R"(listening on https?://127\.0\.0\.1:(\d+))");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(40);
  while (std::chrono::steady_clock::now() < deadline) {
    std::smatch m;
    const std::string err = gateway.err_so_far();
    if (std::regex_search(err, m, listening)) return static_cast<std::uint16_t>(std::stoi(m[1]));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  throw std::runtime_error("velos-gateway did not listen within 40 s: " + gateway.err_so_far());
}

LiveGateway::~LiveGateway() {
  if (gateway_) stop_gateway();
  if (server_) stop_server();
}

std::string LiveGateway::token(const std::string& role) const { return role + "-token-for-the-tests-0123456789"; }
std::string LiveGateway::ws_target(const std::string& role) const { return "/ws?token=" + token(role); }

bool LiveGateway::server_alive() const {
  if (!server_) return false;
  // Not reaped here (the Process does that): a server that has ended is a zombie until then.
  const std::string stat = slurp("/proc/" + std::to_string(server_->pid()) + "/stat");
  const auto paren = stat.rfind(')');
  return paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] != 'Z';
}

std::string LiveGateway::stop_server() {
  if (!server_) return {};
  server_->terminate();
  const ProcessResult r = server_->wait(std::chrono::seconds(20));
  server_.reset();
  return r.err;
}

ProcessResult LiveGateway::stop_gateway() {
  if (!gateway_) return {};
  gateway_->terminate();
  const ProcessResult r = gateway_->wait(std::chrono::seconds(20));
  gateway_.reset();
  return r;
}

}  // namespace velos::test
