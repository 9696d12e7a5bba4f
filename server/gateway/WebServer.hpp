#pragma once
/// The gateway's web side: HTTP and WebSocket over TCP (or TLS), with Boost.Beast, on one
/// io_context thread. It knows nothing of sessions: it asks its Hub what to answer, whom to let
/// in, and hands it each browser's messages.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>

#include "server/gateway/Invites.hpp"

namespace velos::gateway {

struct HttpAnswer {
  unsigned status{200};
  std::string content_type{"text/plain; charset=utf-8"};
  std::string body;
};

/// Close codes of RFC 6455 that the gateway uses (docs/web-protocol.md).
enum class CloseCode : std::uint16_t {
  Normal = 1000, Unsupported = 1003, InvalidPayload = 1007, Policy = 1008, TooBig = 1009,
};

/// One browser's WebSocket. Everything it sends is queued without blocking: text messages in
/// order (at most kMaxQueuedTexts, beyond which the browser is too slow and is closed), and for
/// frames, ship and session states only the newest of each, sent when the previous message has
/// gone out: a slow browser gets fewer frames, never a growing queue.
class BrowserLink {
 public:
  static constexpr std::size_t kMaxQueuedTexts = 256;
  virtual ~BrowserLink() = default;
  [[nodiscard]] virtual std::uint64_t id() const = 0;
  virtual void send_text(std::shared_ptr<const std::string> text) = 0;
  /// Queues what happened before this browser came (the session's events so far), outside the
  /// bound on waiting messages.
  virtual void send_history(const std::vector<std::shared_ptr<const std::string>>& texts) = 0;
  enum class Slot { Session, Ship, Frame };
  /// Replaces what waits in `slot` (Frame: binary, the others: text).
  virtual void offer(Slot slot, std::shared_ptr<const std::string> message) = 0;
  /// Sends a close frame with `reason` (at most 123 bytes) after what is already being written.
  virtual void close(CloseCode code, const std::string& reason) = 0;
  /// Messages and bytes sent so far, frames replaced before they could be sent.
  [[nodiscard]] virtual std::uint64_t frames_sent() const = 0;
  [[nodiscard]] virtual std::uint64_t frames_skipped() const = 0;
  [[nodiscard]] virtual std::uint64_t bytes_sent() const = 0;
};

class Hub {
 public:
  virtual ~Hub() = default;
  /// A plain HTTP GET of `target` (path and query).
  virtual HttpAnswer answer(const std::string& target) = 0;
  /// Who may open the WebSocket at `target` (its query's token); none: HTTP 401.
  virtual std::optional<Invite> admit(const std::string& target) = 0;
  virtual void opened(const std::shared_ptr<BrowserLink>& link, const Invite& who) = 0;
  virtual void message(BrowserLink& link, const std::string& text) = 0;
  virtual void closed(BrowserLink& link) = 0;
};

struct WebServerOptions {
  std::string address{"127.0.0.1"};
  std::uint16_t port{8080};  ///< 0: any free port (see WebServer::port)
  std::filesystem::path tls_cert, tls_key;  ///< both given: HTTPS and WSS only
  double max_rate{60.0};   ///< messages per s a browser may send on average ...
  double burst{120.0};     ///< ... and at once
  std::size_t max_message{16 * 1024};  ///< bytes
  /// Bytes the kernel may hold for a browser that has not read them (SO_SNDBUF). Small keeps what a
  /// slow browser gets fresh (the gateway holds back all but the newest frame); it must still pass
  /// the frames of a fast browser within one round trip: 512 KiB is 4 frames of 10,000 people, and
  /// 5 MB/s at a 100 ms round trip. 0: the kernel's own (it grows to MBs).
  int send_buffer{512 * 1024};
};

class WebServer {
 public:
  /// Binds and listens (throws std::runtime_error naming the address if it cannot, or if the
  /// TLS files do not load); connections are served once `io` runs.
  WebServer(boost::asio::io_context& io, Hub& hub, const WebServerOptions& options);
  ~WebServer();
  [[nodiscard]] std::uint16_t port() const;
  [[nodiscard]] bool tls() const;
  /// Stops accepting; open connections end when their peers or the io_context stop.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace velos::gateway
