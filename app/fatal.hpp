#pragma once
// What ends a command that did not finish (issue 23, docs/cli.md "Exit codes"): an exception
// out of a command, or one that reaches std::terminate (from a fiber or a figure's thread),
// removes the run's temporaries and the output folder it created, says what ran out or what
// failed, and exits with 3.
#include <exception>
#include <string>

namespace labansim::app {

/// The exit code of a run stopped by a resource or an internal error.
inline constexpr int kFatalExit = 3;

/// Installs the terminate handler (once; before any command runs).
void install_fatal_handlers();

/// The message for an exception caught from a command: "out of memory (std::bad_alloc) ..."
/// for a failed allocation, else its type's meaning and what().
std::string fatal_message(std::exception_ptr error, const std::string& while_doing);

}  // namespace labansim::app
