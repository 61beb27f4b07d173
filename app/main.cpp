// labansim command line (app/). Subcommands are registered by their own files; with no
// arguments the built-in default job runs (today: `labansim body`).
#include <CLI/CLI.hpp>
#include <vector>

#include "app/commands.hpp"
#include "app/logging.hpp"

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{
      "labansim: movement notation simulator after Badler, O'Rourke, Smoliar and Weber (1978)"};
  app.require_subcommand(1);
  int exit_code = 0;
  // Logs (docs/cli.md "Logs"), for every command: given before or after the command's name.
  std::string log_level = "warn", log_file;
  app.add_option("--log-level", log_level, "Log level: off, error, warn, info, debug, trace")
      ->check(CLI::IsMember({"off", "error", "warn", "info", "debug", "trace"}));
  app.add_option("--log", log_file, "Log file (default: stderr)");
  app.fallthrough();
  app.parse_complete_callback([&] {
    if (auto r = labansim::app::configure_logging(log_level, log_file); !r) {
      std::cerr << r.error().render();
      throw CLI::RuntimeError(2);
    }
  });
  labansim::app::register_body_command(app, exit_code);
  labansim::app::register_notation_commands(app, exit_code);
  labansim::app::register_run_command(app, exit_code);
  labansim::app::register_convert_command(app, exit_code);
  labansim::app::register_record_command(app, exit_code);
  labansim::app::register_replay_command(app, exit_code);
  labansim::app::register_verify_command(app, exit_code);
  labansim::app::register_serve_command(app, exit_code);
  labansim::app::register_render_command(app, exit_code);
  labansim::app::register_study_command(app, exit_code);
  std::vector<char*> args(argv, argv + argc);
  static char default_job[] = "body";
  if (argc == 1) args.push_back(default_job);
  try {
    app.parse(static_cast<int>(args.size()), args.data());
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  return exit_code;
}
