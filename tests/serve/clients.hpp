#pragma once
// Clients of `labansim serve` for the abuse test, on Boost.Beast, synchronous, every operation
// under a deadline so that a test can never hang: raw bytes, HTTP requests, WebSocket runs.
#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <sys/socket.h>
#include <sys/time.h>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace labansim::test {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = boost::asio::ip::tcp;

struct Address {
  std::string host;
  std::string port;
  /// From "http://HOST:PORT/".
  static Address of(const std::string& url) {
    const auto host = url.find("://") + 3;
    const auto colon = url.find(':', host);
    return {url.substr(host, colon - host), url.substr(colon + 1, url.find('/', colon) - colon - 1)};
  }
};

/// Every blocking read or write on `s` fails after `seconds` (Beast's expiry bounds only
/// asynchronous operations).
inline void bound_blocking(tcp::socket& s, int seconds) {
  timeval t{seconds, 0};
  ::setsockopt(s.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &t, sizeof t);
  ::setsockopt(s.native_handle(), SOL_SOCKET, SO_SNDTIMEO, &t, sizeof t);
}

inline beast::tcp_stream connect(boost::asio::io_context& io, const Address& a) {
  tcp::socket s(io);
  boost::asio::connect(s, tcp::resolver(io).resolve(a.host, a.port));
  bound_blocking(s, 60);
  return beast::tcp_stream(std::move(s));
}

/// Sends `bytes` as they are and reads the status of the answer (0: none, the connection was
/// closed or nothing came within 10 s).
inline int raw_status(const Address& a, const std::string& bytes) {
  boost::asio::io_context io;
  beast::tcp_stream s = connect(io, a);
  beast::error_code ec;
  s.expires_after(std::chrono::seconds(10));
  boost::asio::write(s, boost::asio::buffer(bytes), ec);
  beast::flat_buffer b;
  http::response<http::string_body> res;
  http::read(s, b, res, ec);
  return ec ? 0 : res.result_int();
}

/// GET `target`: status and body.
inline std::pair<int, std::string> get(const Address& a, const std::string& target) {
  boost::asio::io_context io;
  beast::tcp_stream s = connect(io, a);
  http::request<http::empty_body> req(http::verb::get, target, 11);
  req.set(http::field::host, a.host);
  http::write(s, req);
  beast::flat_buffer b;
  http::response<http::string_body> res;
  http::read(s, b, res);
  return {res.result_int(), res.body()};
}

/// What one WebSocket run gave: every message, parsed.
struct RunMessages {
  std::vector<nlohmann::json> messages;
  std::vector<std::string> frames;  // the frame objects as text, exactly as sent
  std::string error;                // a transport error, if any
  bool ended() const {
    return !messages.empty() && messages.back().at("type") == "end";
  }
  bool failed() const {
    return !messages.empty() && messages.back().at("type") == "error";
  }
};

/// Opens /api/run, sends `request`, reads until its end or error (at most `seconds`).
inline RunMessages run(const Address& a, const nlohmann::json& request, int seconds = 120) {
  RunMessages out;
  try {
    boost::asio::io_context io;
    websocket::stream<beast::tcp_stream> ws(connect(io, a));
    beast::get_lowest_layer(ws).expires_after(std::chrono::seconds(seconds));
    ws.handshake(a.host, "/api/run");
    ws.write(boost::asio::buffer(request.dump()));
    for (;;) {
      beast::flat_buffer b;
      ws.read(b);
      const std::string text = beast::buffers_to_string(b.data());
      auto m = nlohmann::json::parse(text);
      if (m.at("type") == "frame") {
        // The frame object as the server wrote it: after `"frame":`, before the last `}`.
        const auto at = text.find("\"frame\":") + 8;
        out.frames.push_back(text.substr(at, text.size() - at - 1));
        continue;
      }
      const bool last = m.at("type") == "end" || m.at("type") == "error";
      out.messages.push_back(std::move(m));
      if (last) break;
    }
    beast::get_lowest_layer(ws).expires_after(std::chrono::seconds(5));
    beast::error_code ec;
    ws.close(websocket::close_code::normal, ec);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace labansim::test
