// `labansim serve [SCORE...]`: the viewer's local web server (serve/server.hpp, docs/viewer.md).
// Prints the address to open on stdout, logs access and errors through spdlog on stderr, and
// stops cleanly on Ctrl-C (SIGINT) or SIGTERM: exit 0.
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "app/run_events.hpp"
#include "exporters/report.hpp"
#include "serve/server.hpp"

namespace labansim::app {
namespace {

struct ServeCommand {
  serve::ServerOptions server;
  std::string viewer = LABANSIM_VIEWER_DIR;
  std::string root = ".";
};

int serve_scores(ServeCommand& o) {
  // The log goes to stderr: stdout has the address only.
  spdlog::set_default_logger(spdlog::stderr_color_mt("serve"));
  o.server.viewer = o.viewer;
  o.server.root = o.root;
  o.server.report = [](const network::SimulationResult& r) {
    std::ostringstream out;
    exporters::write_report(out, exporters::frames_of(r.figures, r.seconds_per_unit), events_of(r));
    return out.str();
  };
  boost::asio::io_context io;
  std::unique_ptr<serve::Server> server;
  try {
    server = std::make_unique<serve::Server>(io, o.server);
  } catch (const std::exception& e) {
    std::cerr << "labansim serve: error: cannot serve on " << o.server.host << ":"
              << o.server.port << ": " << e.what() << "\n";
    return 2;
  }
  if (!std::filesystem::exists(std::filesystem::path(o.viewer) / "node_modules" / "three"))
    spdlog::warn("{}/node_modules/three is missing: the page cannot draw; run scripts/setup.sh",
                 o.viewer);
  const auto at = server->endpoint();
  std::cout << "labansim serve: http://" << at.address().to_string() << ":" << at.port() << "/"
            << std::endl;
  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](boost::system::error_code, int signal) {
    spdlog::info("signal {}: stopping", signal);
    server->stop();
    io.stop();
  });
  io.run();
  server.reset();  // waits for the runs in progress
  spdlog::info("stopped");
  return 0;
}

}  // namespace

void register_serve_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ServeCommand>();
  CLI::App* cmd = app.add_subcommand("serve", "Serve the viewer: see scores run in a browser");
  cmd->add_option("scores", o->server.scores,
                  "Scores or folders of scores to list, relative to --root (default: all)");
  cmd->add_option("--port", o->server.port, "TCP port (0: any free port)");
  cmd->add_option("--host", o->server.host, "Address to listen on (default 127.0.0.1)");
  cmd->add_option("--root", o->root, "Folder the scores are read from (default .)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--viewer", o->viewer, "The viewer's files (default the source tree's viewer/)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--workers", o->server.workers, "Threads for the simulations")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--client-buffer", o->server.client_buffer,
                  "Bytes a WebSocket client may let wait before it is dropped")
      ->check(CLI::Range(std::size_t{1024}, std::size_t{1} << 32));
  cmd->add_option("--max-seconds", o->server.run.max_score_seconds,
                  "Longest score a run may last (seconds of score time)")
      ->check(CLI::Range(0.001, 1e6));
  cmd->callback([o, &exit_code] { exit_code = serve_scores(*o); });
}

}  // namespace labansim::app
