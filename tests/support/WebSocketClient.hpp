#pragma once
/// A WebSocket client for tests and benchmarks of velos-gateway (Boost.Beast): every read has a
/// deadline, so a test never hangs on a gateway that says nothing.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace velos::test {

struct WsMessage {
  bool binary{false};
  std::string data;
};

class WebSocketClient {
 public:
  /// Connects to 127.0.0.1:`port` and opens `target` (e.g. "/ws?token=..."). Throws
  /// std::runtime_error with the HTTP status if the gateway refuses the upgrade.
  /// `receive_buffer` > 0: SO_RCVBUF in bytes (a small one stands for a browser that reads slowly).
  WebSocketClient(std::uint16_t port, const std::string& target, int receive_buffer = 0);
  ~WebSocketClient();

  /// The next message, or none if `timeout` passed or the connection closed (then closed() holds).
  std::optional<WsMessage> read(std::chrono::milliseconds timeout);
  void send_text(const std::string& text);
  void send_binary(const std::string& data);
  [[nodiscard]] bool closed() const;
  /// The close frame the gateway sent: its code (0 if none yet) and reason.
  [[nodiscard]] std::uint16_t close_code() const;
  [[nodiscard]] std::string close_reason() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The HTTP status the gateway answers a WebSocket upgrade of `target` with (101: switching).
unsigned upgrade_status(std::uint16_t port, const std::string& target);

/// An HTTP GET on 127.0.0.1:`port`: its status and body.
std::pair<unsigned, std::string> http_get(std::uint16_t port, const std::string& target);

/// Over TLS, trusting only `ca_file` and checking the certificate's name is 127.0.0.1: an HTTPS GET
/// (status and body), and the first message of a WSS connection to `target`.
std::pair<unsigned, std::string> https_get(std::uint16_t port, const std::string& target, const std::string& ca_file);
std::string wss_first_message(std::uint16_t port, const std::string& target, const std::string& ca_file);

}  // namespace velos::test
