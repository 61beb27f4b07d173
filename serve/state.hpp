#pragma once
// The server's insides shared by its sessions (serve/server.hpp). Everything but `pool`,
// `stopping` and `options` is touched on the I/O thread only.
#include <atomic>
#include <boost/asio/thread_pool.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>
#include <memory>
#include <string_view>

#include "serve/server.hpp"

namespace labansim::serve {

namespace http = boost::beast::http;
using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

struct Server::State {
  State(boost::asio::io_context& io, ServerOptions o);

  ServerOptions options;
  /// Canonical: the viewer's folder and the scores' root.
  std::filesystem::path viewer, root;
  boost::asio::io_context& io;
  boost::asio::ip::tcp::acceptor acceptor;
  boost::asio::thread_pool pool;
  /// Set by stop(): runs send nothing more, sessions end.
  std::atomic<bool> stopping{false};
  /// Open connections (HTTP and WebSocket).
  std::size_t connections = 0;
};

/// Beast's string views (Boost's in 1.74) as the standard's, and back.
inline std::string_view std_view(boost::beast::string_view s) { return {s.data(), s.size()}; }
inline boost::beast::string_view beast_view(std::string_view s) { return {s.data(), s.size()}; }

/// The answer to a plain HTTP request (every route but the WebSocket's), with its status.
Response respond(const Server::State& state, const Request& request);
/// A response of `status` with a one-line text body.
Response text_response(http::status status, const std::string& text, unsigned version,
                       bool keep_alive);

/// Serves HTTP requests on `socket` until it closes (serve/http_session.cpp).
void start_http_session(std::shared_ptr<Server::State> state, boost::asio::ip::tcp::socket socket);
/// Accepts the WebSocket upgrade `request` on `stream` and serves runs (serve/ws_session.cpp).
void start_ws_session(std::shared_ptr<Server::State> state, boost::beast::tcp_stream stream,
                      Request request);

}  // namespace labansim::serve
