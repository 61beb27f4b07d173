#pragma once
// Subcommand registration for the labansim command line. Each register_* adds one or more
// subcommands to `app`; the callback it installs sets `exit_code` (0 ok, 1 invalid input,
// 2 bad usage or bad body file).
#include <CLI/CLI.hpp>

namespace labansim::app {

void register_body_command(CLI::App& app, int& exit_code);
void register_notation_commands(CLI::App& app, int& exit_code);
void register_run_command(CLI::App& app, int& exit_code);
void register_convert_command(CLI::App& app, int& exit_code);
void register_record_command(CLI::App& app, int& exit_code);
void register_replay_command(CLI::App& app, int& exit_code);
void register_verify_command(CLI::App& app, int& exit_code);
void register_serve_command(CLI::App& app, int& exit_code);
void register_render_command(CLI::App& app, int& exit_code);
void register_study_command(CLI::App& app, int& exit_code);

}  // namespace labansim::app
