#pragma once
// `labansim serve` (issue #18): a small local web server on Boost.Asio and Boost.Beast, one
// io_context. It serves the viewer's static files, the scores under its root, and runs scores
// for clients over a WebSocket, streaming the frames as the simulation produces them. The
// simulations run on a pool of worker threads, never on the I/O thread, so a long run never
// blocks another client. Every limit below bounds what one client can cost the others.
//
// HTTP API (serve/README.md has the whole protocol):
//   GET  /api/scores               {"scores":["examples/walk.score",...]}
//   GET  /api/score?path=P         the text of score P (under the root)
//   POST /api/check                body: a score text; {"diagnostics":[...]} (empty: valid)
//   GET  /api/run (WebSocket)      send {"path":P} or {"name":N,"text":T}; get serve/run_job.hpp's
//                                  messages; one run at a time per socket
//   GET  /anything else            a static file under the viewer folder (serve/paths.hpp)
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "serve/run_job.hpp"

namespace labansim::serve {

struct ServerOptions {
  /// The address to listen on; loopback unless the user asks otherwise.
  std::string host = "127.0.0.1";
  /// 0: any free port (ask Server::endpoint which).
  unsigned short port = 8080;
  /// The viewer's static files (index.html, its modules, node_modules/three).
  std::filesystem::path viewer;
  /// The folder scores are read from; no score outside it is read.
  std::filesystem::path root = ".";
  /// The scores /api/scores lists, files or folders (searched for .score and .lbn files)
  /// relative to `root`; empty: every score under `root`.
  std::vector<std::string> scores;
  /// A request's header and body limits (bytes): past them 431 and 413.
  std::size_t header_limit = 8 * 1024;
  std::size_t body_limit = std::size_t{1} << 20;
  /// A WebSocket client with more than this many bytes waiting to be sent is dropped.
  std::size_t client_buffer = std::size_t{8} << 20;
  /// Connections beyond this many are closed at once.
  std::size_t max_connections = 256;
  /// A request must arrive whole within this time; a WebSocket peer that answers no ping for
  /// this long is dropped.
  std::chrono::seconds timeout{30};
  /// Worker threads for the simulations.
  int workers = 2;
  RunLimits run;
  /// The report of a finished run (see RunSink::report).
  std::function<std::string(const network::SimulationResult&)> report;
};

class Server {
 public:
  /// Binds and listens (a std::system_error when it cannot) and starts accepting on `io`.
  Server(boost::asio::io_context& io, ServerOptions options);
  /// Stops, then waits for the runs in progress (they stop sending at once).
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  boost::asio::ip::tcp::endpoint endpoint() const;
  /// Stops accepting and closes every connection; runs in progress send nothing more. Call on
  /// the I/O thread.
  void stop();

  struct State;

 private:
  std::shared_ptr<State> state_;
};

}  // namespace labansim::serve
