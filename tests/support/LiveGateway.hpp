#pragma once
/// A live session behind velos-gateway, for tests and benchmarks: velos-server on a domain of its
/// own, the gateway with invitations for each role, both ended (SIGTERM, then SIGKILL) with the
/// object.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tests/support/Process.hpp"

namespace velos::test {

struct LiveGatewayOptions {
  std::string scene;                     ///< scene file or folder
  std::uint32_t domain{0};
  std::vector<std::string> server_args;  ///< more arguments of velos-server (e.g. --rate 30)
  std::vector<std::string> gateway_args;
  bool record{true};                     ///< the server records into recording()
  /// A secure session: tools/velos-invite makes a session folder with one invitation per role
  /// ("<role>-person"), and server and gateway run with --secure.
  bool secure{false};
};

/// One decoded binary frame (docs/web-protocol.md).
struct BrowserFrame {
  struct Agent {
    std::uint32_t id;
    double x, y;  ///< m
    std::uint8_t deck, status, flags, heading;
  };
  std::uint64_t tick{0};
  double sim_time{0}, server_ms{0};
  float quantum{0};
  std::vector<Agent> agents;
  /// The agent `id`, or null.
  [[nodiscard]] const Agent* find(std::uint32_t id) const;
};

/// Decodes a binary frame; throws std::runtime_error if it is not one (wrong magic or size).
BrowserFrame decode_browser_frame(const std::string& data);

/// Waits (up to 40 s) for a velos-gateway to print where it listens; its port. Throws with its
/// stderr if it does not.
std::uint16_t wait_until_listening(const Process& gateway);

class LiveGateway {
 public:
  LiveGateway(const std::string& name, const LiveGatewayOptions& options);
  ~LiveGateway();

  [[nodiscard]] std::uint16_t port() const { return port_; }
  /// "/ws?token=..." for a role: designer, crew, passenger, observer.
  [[nodiscard]] std::string ws_target(const std::string& role) const;
  [[nodiscard]] std::string token(const std::string& role) const;
  [[nodiscard]] const std::filesystem::path& recording() const { return recording_; }
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }
  [[nodiscard]] int server_pid() const { return server_ ? server_->pid() : -1; }
  /// Is the server still running?
  [[nodiscard]] bool server_alive() const;
  /// Stops the server cleanly (its recording is then complete); its stderr.
  std::string stop_server();
  /// Stops the gateway cleanly: its exit status (-1 if it had to be killed) and stderr.
  ProcessResult stop_gateway();

 private:
  std::filesystem::path dir_, recording_;
  std::unique_ptr<Process> server_, gateway_;
  std::uint16_t port_{0};
};

}  // namespace velos::test
