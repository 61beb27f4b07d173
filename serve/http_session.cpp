// One HTTP connection (serve/server.hpp): requests read one at a time under the header and body
// limits and the request timeout, answered by serve/routes.cpp, logged; an upgrade to
// /api/run goes to a WebSocket session.
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket/rfc6455.hpp>
#include <optional>
#include <spdlog/spdlog.h>

#include "serve/paths.hpp"
#include "serve/state.hpp"

namespace labansim::serve {
namespace {

namespace beast = boost::beast;
using tcp = boost::asio::ip::tcp;

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(std::shared_ptr<Server::State> state, tcp::socket socket)
      : state_(std::move(state)), stream_(std::move(socket)) {
    ++state_->connections;
    boost::system::error_code ec;
    // Frames are small messages that must leave at once, not wait for the last one's ACK.
    stream_.socket().set_option(tcp::no_delay(true), ec);
    const auto peer = stream_.socket().remote_endpoint(ec);
    peer_ = ec ? "?" : peer.address().to_string() + ":" + std::to_string(peer.port());
  }
  ~HttpSession() { --state_->connections; }

  void read() {
    parser_.emplace();
    parser_->header_limit(static_cast<std::uint32_t>(state_->options.header_limit));
    parser_->body_limit(state_->options.body_limit);
    stream_.expires_after(state_->options.timeout);
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) {
                       self->on_read(ec);
                     });
  }

 private:
  void on_read(beast::error_code ec) {
    if (state_->stopping) return;
    if (ec == http::error::end_of_stream || ec == beast::error::timeout ||
        ec == boost::asio::error::connection_reset || ec == boost::asio::error::operation_aborted)
      return close();
    if (ec) return refuse(ec);
    Request req = parser_->release();
    if (beast::websocket::is_upgrade(req) && target_path(std_view(req.target())) == "/api/run") {
      spdlog::info("{} {} {} websocket", peer_, std::string(req.method_string()),
                   std::string(req.target()));
      stream_.expires_never();
      start_ws_session(state_, std::move(stream_), std::move(req));
      return;
    }
    Response res = respond(*state_, req);
    spdlog::info("{} {} {} {} {}", peer_, std::string(req.method_string()),
                 std::string(req.target()), res.result_int(), res.body().size());
    send(std::move(res));
  }

  /// A request that could not be read: 413 past the body limit, 431 past the header limit,
  /// 400 for anything malformed; then the connection closes.
  void refuse(beast::error_code ec) {
    const http::status status = ec == http::error::body_limit     ? http::status::payload_too_large
                                : ec == http::error::header_limit ? http::status::request_header_fields_too_large
                                                                  : http::status::bad_request;
    spdlog::warn("{} bad request: {} ({})", peer_, ec.message(), static_cast<int>(status));
    send(text_response(status, ec.message(), 11, false));
  }

  void send(Response res) {
    auto message = std::make_shared<Response>(std::move(res));
    stream_.expires_after(state_->options.timeout);
    http::async_write(stream_, *message,
                      [self = shared_from_this(), message](beast::error_code ec, std::size_t) {
                        if (ec || !message->keep_alive() || self->state_->stopping)
                          return self->close();
                        self->read();
                      });
  }

  void close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    stream_.close();
  }

  std::shared_ptr<Server::State> state_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::string peer_;
};

}  // namespace

void start_http_session(std::shared_ptr<Server::State> state, tcp::socket socket) {
  std::make_shared<HttpSession>(std::move(state), std::move(socket))->read();
}

}  // namespace labansim::serve
