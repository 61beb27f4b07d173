#pragma once
// Runs the command lines of a study's runs as child processes, at most `jobs` at once
// (posix_spawn), each one's stderr into its log file, stdout to /dev/null. The children are
// independent `labansim run` processes, so the outputs are those of a serial study whatever
// `jobs` is (docs/study.md).
#include <functional>
#include <string>
#include <vector>

namespace labansim::app {

/// One command: its argv and the file its stderr goes to.
struct ChildCommand {
  std::vector<std::string> arguments;
  std::string log;
};

/// Runs every command; `done(i, exit_status)` is called on this thread as each ends (status
/// 127 when it could not be started). Returns the exit statuses in command order.
std::vector<int> run_children(const std::vector<ChildCommand>& commands, int jobs,
                              const std::function<void(std::size_t, int)>& done);

}  // namespace labansim::app
