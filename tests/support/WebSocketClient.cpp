#include "tests/support/WebSocketClient.hpp"

#include <stdexcept>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/beast/websocket/ssl.hpp>

namespace velos::test {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

struct WebSocketClient::Impl {
  asio::io_context io;
  websocket::stream<beast::tcp_stream> ws{io};
  bool closed{false};
};

WebSocketClient::WebSocketClient(std::uint16_t port, const std::string& target, int receive_buffer)
    : impl_(std::make_unique<Impl>()) {
  auto& lowest = beast::get_lowest_layer(impl_->ws);
  if (receive_buffer > 0) {
    lowest.socket().open(tcp::v4());
    lowest.socket().set_option(asio::socket_base::receive_buffer_size(receive_buffer));
  }
  lowest.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  websocket::response_type answer;
  boost::system::error_code ec;
  impl_->ws.read_message_max(64 * 1024 * 1024);
  impl_->ws.handshake(answer, "127.0.0.1", target, ec);
  if (ec) throw std::runtime_error("the gateway refused the WebSocket: HTTP " + std::to_string(answer.result_int()) + " (" + ec.message() + ")");
}

WebSocketClient::~WebSocketClient() {
  if (impl_->closed) return;
  boost::system::error_code ec;
  beast::get_lowest_layer(impl_->ws).socket().close(ec);
}

std::optional<WsMessage> WebSocketClient::read(std::chrono::milliseconds timeout) {
  if (impl_->closed) return std::nullopt;
  beast::flat_buffer buffer;
  boost::system::error_code result;
  bool done = false;
  beast::get_lowest_layer(impl_->ws).expires_after(timeout);
  impl_->ws.async_read(buffer, [&](boost::system::error_code ec, std::size_t) {
    result = ec;
    done = true;
  });
  impl_->io.restart();
  impl_->io.run();
  if (!done || result) {
    impl_->closed = true;  // a timeout closes the socket too: this client is done
    return std::nullopt;
  }
  return WsMessage{!impl_->ws.got_text(), beast::buffers_to_string(buffer.data())};
}

void WebSocketClient::send_text(const std::string& text) {
  impl_->ws.text(true);
  impl_->ws.write(asio::buffer(text));
}

void WebSocketClient::send_binary(const std::string& data) {
  impl_->ws.binary(true);
  impl_->ws.write(asio::buffer(data));
}

bool WebSocketClient::closed() const { return impl_->closed; }
std::uint16_t WebSocketClient::close_code() const { return static_cast<std::uint16_t>(impl_->ws.reason().code); }
std::string WebSocketClient::close_reason() const { return std::string(impl_->ws.reason().reason.c_str()); }

unsigned upgrade_status(std::uint16_t port, const std::string& target) {
  asio::io_context io;
  beast::tcp_stream stream(io);
  stream.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  http::request<http::empty_body> req{http::verb::get, target, 11};
  req.set(http::field::host, "127.0.0.1");
  req.set(http::field::connection, "Upgrade");
  req.set(http::field::upgrade, "websocket");
  req.set(http::field::sec_websocket_version, "13");
  req.set(http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
  http::write(stream, req);
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.skip(false);
  http::read_header(stream, buffer, parser);
  boost::system::error_code ec;
  stream.socket().shutdown(tcp::socket::shutdown_both, ec);
  return parser.get().result_int();
}

std::pair<unsigned, std::string> http_get(std::uint16_t port, const std::string& target) {
  asio::io_context io;
  beast::tcp_stream stream(io);
  stream.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  http::request<http::empty_body> req{http::verb::get, target, 11};
  req.set(http::field::host, "127.0.0.1");
  http::write(stream, req);
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(64 * 1024 * 1024);
  http::read(stream, buffer, parser);
  boost::system::error_code ec;
  stream.socket().shutdown(tcp::socket::shutdown_both, ec);
  return {parser.get().result_int(), parser.get().body()};
}

namespace {

using TlsStream = beast::ssl_stream<beast::tcp_stream>;

std::unique_ptr<TlsStream> tls_connect(asio::io_context& io, asio::ssl::context& ctx, std::uint16_t port, const std::string& ca_file) {
  ctx.load_verify_file(ca_file);
  ctx.set_verify_mode(asio::ssl::verify_peer);
  auto s = std::make_unique<TlsStream>(io, ctx);
  s->set_verify_callback(asio::ssl::host_name_verification("127.0.0.1"));
  beast::get_lowest_layer(*s).connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  beast::get_lowest_layer(*s).expires_after(std::chrono::seconds(10));
  s->handshake(asio::ssl::stream_base::client);
  return s;
}

}  // namespace

std::pair<unsigned, std::string> https_get(std::uint16_t port, const std::string& target, const std::string& ca_file) {
  asio::io_context io;
  asio::ssl::context ctx(asio::ssl::context::tls_client);
  auto s = tls_connect(io, ctx, port, ca_file);
  http::request<http::empty_body> req{http::verb::get, target, 11};
  req.set(http::field::host, "127.0.0.1");
  http::write(*s, req);
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(64 * 1024 * 1024);
  http::read(*s, buffer, parser);
  return {parser.get().result_int(), parser.get().body()};
}

std::string wss_first_message(std::uint16_t port, const std::string& target, const std::string& ca_file) {
  asio::io_context io;
  asio::ssl::context ctx(asio::ssl::context::tls_client);
  auto s = tls_connect(io, ctx, port, ca_file);
  websocket::stream<TlsStream&> ws(*s);
  ws.handshake("127.0.0.1", target);
  beast::flat_buffer buffer;
  ws.read(buffer);
  return beast::buffers_to_string(buffer.data());
}

}  // namespace velos::test
