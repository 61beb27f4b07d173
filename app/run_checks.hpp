#pragma once
// Checks of the command line's options and output paths that come before any simulation
// (issue 23, docs/cli.md "Limits" and "Output files"), and the options that raise the limits.
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/budget.hpp"
#include "support/result.hpp"

namespace labansim::app {

/// A CLI11 check that refuses NaN and the infinities (CLI::Range lets NaN through).
CLI::Validator finite_number();

/// Adds `--max-input` to `cmd` (every command that reads a file).
void add_input_limit(CLI::App& cmd, Limits& limits);
/// Adds `--max-frames`, `--max-memory`, `--max-output` and `--max-input` to `cmd` (`run`).
void add_run_limits(CLI::App& cmd, Limits& limits);

/// "the file has no figure": an error for `run`, a warning for `check` (docs/cli.md).
Diagnostic no_figure(const std::string& file);

/// The output files of a run, before any is opened: none may be a directory, and no two may
/// be the same file (by their absolute, normal paths, and by identity when they exist). An
/// error names the path and the options that gave it.
Result<void> check_output_paths(const std::vector<std::filesystem::path>& targets,
                                const std::vector<std::string>& options);

/// Creates the folder `out` (and its missing parents) when it does not exist; the folders made,
/// deepest first, registered for removal on a fatal signal (exporters/temporaries.hpp). An
/// error gives errno's reason.
Result<std::vector<std::filesystem::path>> make_output_folder(const std::filesystem::path& out);

/// Removes the temporaries of dead processes beside every target (docs/outputs.md).
void remove_stale_temporaries_beside(const std::vector<std::filesystem::path>& targets);

}  // namespace labansim::app
