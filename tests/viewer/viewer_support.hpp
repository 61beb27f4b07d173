#pragma once
// What the viewer's tests share besides ../command_support.hpp: finding the
// npm packages scripts/setup.sh --test installs from tests/viewer/package.json into
// <build dir>/node-viewer (the validator, three.js, puppeteer-core).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "../command_support.hpp"

namespace labansim::test {

/// The node_modules holding `marker` (a path inside it): $LABANSIM_VIEWER_NODE_DIR if set,
/// else this build tree's node-viewer/, else the default build tree's; empty when none has it.
inline std::filesystem::path viewer_node_modules(const std::filesystem::path& marker) {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("LABANSIM_VIEWER_NODE_DIR")) dirs.emplace_back(env);
  dirs.emplace_back(LABANSIM_VIEWER_NODE_DIR);
  dirs.emplace_back(std::filesystem::path(LABANSIM_SOURCE_DIR) / "build" / "node-viewer");
  for (const auto& d : dirs) {
    if (std::filesystem::exists(d / "node_modules" / marker)) return d / "node_modules";
  }
  return {};
}

/// `labansim serve ARGS --port 0` started as a user starts it, its standard error in `log`;
/// `url` is the address it printed ("http://127.0.0.1:PORT/"), empty when it did not start.
/// Stopped by SIGINT (Ctrl-C) in `stop()` or the destructor.
class ServerProcess {
 public:
  ServerProcess(const std::vector<std::string>& args, const std::filesystem::path& log) {
    int out[2];
    if (::pipe(out) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], 1);
      ::close(out[0]);
      const std::string err = log.string();
      std::FILE* f = std::freopen(err.c_str(), "w", stderr);
      (void)f;
      std::vector<std::string> all{LABANSIM_BINARY, "serve", "--port", "0"};
      all.insert(all.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (auto& a : all) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(out[1]);
    std::string line;
    char c = 0;
    while (::read(out[0], &c, 1) == 1 && c != '\n') line.push_back(c);
    ::close(out[0]);
    const auto at = line.find("http://");
    if (at != std::string::npos) url = line.substr(at);
  }
  ~ServerProcess() { stop(); }
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  /// SIGINT, then its exit code (-1: it did not exit by itself within 20 s and was killed).
  int stop() {
    if (pid_ <= 0) return status_;
    ::kill(pid_, SIGINT);
    int status = 0;
    for (int i = 0; i < 200; ++i) {
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return status_ = -1;
  }
  int pid() const { return pid_; }

  std::string url;

 private:
  int pid_ = -1;
  int status_ = -1;
};

}  // namespace labansim::test
