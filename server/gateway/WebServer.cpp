#include "server/gateway/WebServer.hpp"

#include <chrono>
#include <utility>
#include <deque>
#include <stdexcept>

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/redirect_error.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/beast/websocket/ssl.hpp>

#include "common/app/TokenBucket.hpp"

namespace velos::gateway {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using asio::awaitable;
using asio::use_awaitable;

namespace {

constexpr auto kHttpTimeout = std::chrono::seconds(30);
constexpr std::size_t kHardMessageLimit = 1024 * 1024;  // bytes
constexpr const char* kServerName = "velos-gateway";

template <typename Stream>
class WebSocketLink : public BrowserLink, public std::enable_shared_from_this<WebSocketLink<Stream>> {
 public:
  WebSocketLink(Stream stream, Hub& hub, Invite who, std::uint64_t id, const WebServerOptions& o)
      : ws_(std::move(stream)), wake_(ws_.get_executor()), hub_(hub), who_(std::move(who)), id_(id),
        limit_(o.max_rate, o.burst, std::chrono::steady_clock::now()), max_message_(o.max_message) {
    // Beast's own limit drops the connection at once, and browsers then see no close frame (1006):
    // a message over the protocol's limit is read (up to this hard one) and closed for properly.
    ws_.read_message_max(std::max<std::size_t>(o.max_message, kHardMessageLimit));
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& r) { r.set(http::field::server, kServerName); }));
  }

  awaitable<void> run(http::request<http::string_body> request) {
    auto self = this->shared_from_this();
    try {
      co_await ws_.async_accept(request, use_awaitable);
    } catch (const boost::system::system_error&) {
      co_return;
    }
    hub_.opened(self, who_);
    asio::co_spawn(ws_.get_executor(), write_loop(self), asio::detached);
    co_await read_loop();
    done_ = true;
    wake_.cancel();
    hub_.closed(*this);
  }

  std::uint64_t id() const override { return id_; }

  void send_text(std::shared_ptr<const std::string> text) override {
    if (closing_) return;
    if (texts_.size() >= kMaxQueuedTexts + history_left_) {
      close(CloseCode::Policy, "too slow: " + std::to_string(kMaxQueuedTexts) + " messages wait to be read");
      return;
    }
    texts_.push_back(std::move(text));
    wake_.cancel();
  }

  void send_history(const std::vector<std::shared_ptr<const std::string>>& texts) override {
    if (closing_) return;
    texts_.insert(texts_.end(), texts.begin(), texts.end());
    history_left_ += texts.size();
    wake_.cancel();
  }

  void offer(Slot slot, std::shared_ptr<const std::string> message) override {
    if (closing_) return;
    auto& s = slots_[static_cast<int>(slot)];
    if (slot == Slot::Frame && s) ++frames_skipped_;
    s = std::move(message);
    wake_.cancel();
  }

  void close(CloseCode code, const std::string& reason) override {
    if (closing_) return;
    closing_ = true;
    close_reason_.code = static_cast<websocket::close_code>(code);
    close_reason_.reason = reason.substr(0, 123);
    wake_.cancel();
  }

  std::uint64_t frames_sent() const override { return frames_sent_; }
  std::uint64_t frames_skipped() const override { return frames_skipped_; }
  std::uint64_t bytes_sent() const override { return bytes_sent_; }

 private:
  awaitable<void> read_loop() {
    beast::flat_buffer buffer;
    try {
      while (!closing_) {
        buffer.clear();
        co_await ws_.async_read(buffer, use_awaitable);
        if (closing_) break;
        if (!ws_.got_text()) {
          close(CloseCode::Unsupported, "binary messages are not accepted");
          continue;
        }
        if (buffer.size() > max_message_) {
          close(CloseCode::TooBig, "message too big: over " + std::to_string(max_message_) + " bytes");
          continue;
        }
        if (!limit_.take(std::chrono::steady_clock::now())) {
          close(CloseCode::Policy, "flooding: more than the allowed messages a second");
          continue;
        }
        hub_.message(*this, beast::buffers_to_string(buffer.data()));
      }
      // Our close frame is out (or about to be): wait for the peer's, which ends the read.
      while (true) {
        buffer.clear();
        co_await ws_.async_read(buffer, use_awaitable);
      }
    } catch (const boost::system::system_error&) {
      // closed by either side, timed out, or a protocol error (too big: Beast sent 1009 itself)
    }
  }

  std::shared_ptr<const std::string> next(bool& text) {
    text = true;
    if (!texts_.empty()) {
      auto m = std::move(texts_.front());
      texts_.pop_front();
      if (history_left_ > 0) --history_left_;
      return m;
    }
    for (int s = 0; s < 3; ++s)
      if (slots_[s]) {
        text = s != static_cast<int>(Slot::Frame);
        return std::exchange(slots_[s], nullptr);
      }
    return nullptr;
  }

  awaitable<void> write_loop(std::shared_ptr<WebSocketLink> self) {
    try {
      while (!done_) {
        if (closing_) {
          co_await ws_.async_close(close_reason_, use_awaitable);
          break;
        }
        bool text = true;
        auto message = next(text);
        if (!message) {
          boost::system::error_code ec;
          wake_.expires_at(asio::steady_timer::time_point::max());
          co_await wake_.async_wait(asio::redirect_error(use_awaitable, ec));
          continue;
        }
        ws_.text(text);
        co_await ws_.async_write(asio::buffer(*message), use_awaitable);
        bytes_sent_ += message->size();
        if (!text) ++frames_sent_;
      }
    } catch (const boost::system::system_error&) {
    }
    (void)self;
  }

  websocket::stream<Stream> ws_;
  asio::steady_timer wake_;
  Hub& hub_;
  Invite who_;
  std::uint64_t id_;
  app::TokenBucket limit_;  // messages this browser may send
  std::size_t max_message_;  // bytes
  std::deque<std::shared_ptr<const std::string>> texts_;
  std::size_t history_left_{0};  // of texts_, how many are history (not bounded)
  std::shared_ptr<const std::string> slots_[3];
  bool closing_{false}, done_{false};
  websocket::close_reason close_reason_;
  std::uint64_t frames_sent_{0}, frames_skipped_{0}, bytes_sent_{0};
};

http::response<http::string_body> response_of(const HttpAnswer& a, unsigned version, bool keep_alive) {
  http::response<http::string_body> r{static_cast<http::status>(a.status), version};
  r.set(http::field::server, kServerName);
  r.set(http::field::content_type, a.content_type);
  r.set(http::field::cache_control, "no-store");
  r.set("X-Content-Type-Options", "nosniff");
  r.keep_alive(keep_alive);
  r.body() = a.body;
  r.prepare_payload();
  return r;
}

}  // namespace

struct WebServer::Impl {
  asio::io_context& io;
  Hub& hub;
  WebServerOptions options;
  tcp::acceptor acceptor;
  std::optional<asio::ssl::context> tls;
  std::uint64_t next_id{1};

  Impl(asio::io_context& io_, Hub& hub_, const WebServerOptions& o) : io(io_), hub(hub_), options(o), acceptor(io_) {
    boost::system::error_code ec;
    const auto address = asio::ip::make_address(o.address, ec);
    if (ec) throw std::runtime_error("cannot listen on '" + o.address + "': not an IP address");
    const tcp::endpoint at(address, o.port);
    acceptor.open(at.protocol(), ec);
    if (!ec) acceptor.set_option(asio::socket_base::reuse_address(true), ec);
    if (!ec) acceptor.bind(at, ec);
    if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
    if (ec) throw std::runtime_error("cannot listen on " + o.address + ":" + std::to_string(o.port) + ": " + ec.message());
    if (!o.tls_cert.empty()) {
      tls.emplace(asio::ssl::context::tls_server);
      tls->set_options(asio::ssl::context::default_workarounds | asio::ssl::context::no_sslv2 |
                       asio::ssl::context::no_sslv3 | asio::ssl::context::no_tlsv1 | asio::ssl::context::no_tlsv1_1);
      tls->use_certificate_chain_file(o.tls_cert.string(), ec);
      if (ec) throw std::runtime_error("cannot read the TLS certificate " + o.tls_cert.string() + ": " + ec.message());
      tls->use_private_key_file(o.tls_key.string(), asio::ssl::context::pem, ec);
      if (ec) throw std::runtime_error("cannot read the TLS key " + o.tls_key.string() + ": " + ec.message());
    }
  }

  awaitable<void> accept_loop() {
    for (;;) {
      boost::system::error_code ec;
      tcp::socket socket = co_await acceptor.async_accept(asio::redirect_error(use_awaitable, ec));
      if (ec == asio::error::operation_aborted || !acceptor.is_open()) co_return;
      if (ec) continue;  // e.g. out of descriptors: the next accept may work
      // Frames are written whole and at once: Nagle's wait for an acknowledgement (up to the
      // peer's delayed-ACK 40 ms) would only add latency.
      socket.set_option(tcp::no_delay(true), ec);
      if (options.send_buffer > 0) socket.set_option(asio::socket_base::send_buffer_size(options.send_buffer), ec);
      if (tls) asio::co_spawn(io, serve_tls(std::move(socket)), asio::detached);
      else asio::co_spawn(io, serve(beast::tcp_stream(std::move(socket))), asio::detached);
    }
  }

  awaitable<void> serve_tls(tcp::socket socket) {
    beast::ssl_stream<beast::tcp_stream> stream(beast::tcp_stream(std::move(socket)), *tls);
    beast::get_lowest_layer(stream).expires_after(kHttpTimeout);
    try {
      co_await stream.async_handshake(asio::ssl::stream_base::server, use_awaitable);
    } catch (const boost::system::system_error&) {
      co_return;
    }
    co_await serve(std::move(stream));
  }

  template <typename Stream>
  awaitable<void> serve(Stream stream) {
    beast::flat_buffer buffer;
    try {
      for (;;) {
        beast::get_lowest_layer(stream).expires_after(kHttpTimeout);
        http::request_parser<http::string_body> parser;
        parser.header_limit(16 * 1024);
        parser.body_limit(16 * 1024);
        co_await http::async_read(stream, buffer, parser, use_awaitable);
        http::request<http::string_body> request = parser.release();
        const std::string target(request.target());
        if (websocket::is_upgrade(request)) {
          std::optional<Invite> who = target.rfind("/ws", 0) == 0 ? hub.admit(target) : std::nullopt;
          if (!who) {
            const HttpAnswer refused{401, "text/plain; charset=utf-8", "no valid invitation token: open the page with ?token=...\n"};
            co_await http::async_write(stream, response_of(refused, request.version(), false), use_awaitable);
            break;
          }
          beast::get_lowest_layer(stream).expires_never();
          auto link = std::make_shared<WebSocketLink<Stream>>(std::move(stream), hub, *who, next_id++, options);
          co_await link->run(std::move(request));
          co_return;
        }
        HttpAnswer answer = request.method() == http::verb::get || request.method() == http::verb::head
                                ? hub.answer(target)
                                : HttpAnswer{405, "text/plain; charset=utf-8", "only GET\n"};
        auto response = response_of(answer, request.version(), request.keep_alive());
        if (request.method() == http::verb::head) response.body().clear();
        co_await http::async_write(stream, response, use_awaitable);
        if (!request.keep_alive()) break;
      }
    } catch (const boost::system::system_error&) {
      co_return;  // the peer went, timed out, or sent what is not HTTP
    }
    boost::system::error_code ec;
    beast::get_lowest_layer(stream).socket().shutdown(tcp::socket::shutdown_send, ec);
  }
};

WebServer::WebServer(asio::io_context& io, Hub& hub, const WebServerOptions& options)
    : impl_(std::make_unique<Impl>(io, hub, options)) {
  asio::co_spawn(io, impl_->accept_loop(), asio::detached);
}

WebServer::~WebServer() = default;

std::uint16_t WebServer::port() const { return impl_->acceptor.local_endpoint().port(); }
bool WebServer::tls() const { return impl_->tls.has_value(); }

void WebServer::stop() {
  boost::system::error_code ec;
  impl_->acceptor.close(ec);
}

}  // namespace velos::gateway
