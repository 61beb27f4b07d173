// What the hostile-input tests (issue 23) share: the real binary run as a child with its exit,
// its stderr, its CPU time and peak memory (wait4's rusage), a folder of the test's own, and
// a snapshot of the files under a folder, to assert that a refused run leaves nothing new.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace labansim::hostile {

namespace fs = std::filesystem;

/// How a child run of labansim ended.
struct Outcome {
  /// The exit code; -1 when it died of a signal (then `signal` is set).
  int exit_code = -1;
  int signal = 0;
  std::string err;
  /// User + system CPU time and peak resident memory of the child (getrusage of wait4).
  double cpu_seconds = 0;
  long peak_rss_kb = 0;
};

/// Options of a child run.
struct Child {
  /// Address-space limit (RLIMIT_AS) in bytes; 0: none.
  rlim_t address_space = 0;
  /// Wall-clock seconds after which the child is killed (a hang shows as SIGKILL).
  int watchdog_seconds = 120;
};

inline double seconds_of(const timeval& t) {
  return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6;
}

/// Runs `labansim ARGS...` (stdout discarded, stderr kept) and waits for it.
inline Outcome run(const std::vector<std::string>& args, const Child& child = {}) {
  const fs::path err_file =
      fs::temp_directory_path() / ("labansim_hostile_err_" + std::to_string(::getpid()));
  std::vector<std::string> argv_text{LABANSIM_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out = ::open("/dev/null", O_WRONLY);
    const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    if (child.address_space > 0) {
      const rlimit r{child.address_space, child.address_space};
      ::setrlimit(RLIMIT_AS, &r);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  Outcome o;
  int status = 0;
  rusage ru{};
  const auto start = std::chrono::steady_clock::now();
  while (::wait4(pid, &status, WNOHANG, &ru) == 0) {
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(child.watchdog_seconds))
      ::kill(pid, SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  o.cpu_seconds = seconds_of(ru.ru_utime) + seconds_of(ru.ru_stime);
  o.peak_rss_kb = ru.ru_maxrss;
  std::ifstream in(err_file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  o.err = ss.str();
  std::error_code ec;
  fs::remove(err_file, ec);
  return o;
}

/// A fresh empty folder for one test, removed when the test program ends.
inline fs::path fresh_dir(const std::string& name) {
  struct Made {
    std::vector<fs::path> dirs;
    ~Made() {
      std::error_code ec;
      for (const auto& d : dirs) fs::remove_all(d, ec);
    }
  };
  static Made made;
  const fs::path d =
      fs::temp_directory_path() / ("labansim_hostile_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  made.dirs.push_back(d);
  return d;
}

inline void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// Every path under `dir` (recursively), for before/after comparisons.
inline std::set<std::string> files_under(const fs::path& dir) {
  std::set<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    out.insert(it->path().string());
  return out;
}

/// A score of one figure whose left wrist does `body` ("null 1", ...).
inline std::string one_stream(const std::string& body) {
  return "figure a {\n  stream left wrist {\n    " + body + "\n  }\n}\n";
}

/// Runs `labansim ARGS...` and expects it refused: exit code `code`, stderr holding every one
/// of `words`, under 5 s of CPU time (the child's, so that a loaded machine does not count),
/// and no file under `dir` new or gone (the output folder it names included).
inline Outcome expect_refused(const fs::path& dir, const std::vector<std::string>& args, int code,
                              const std::vector<std::string>& words, const Child& child = {}) {
  const auto before = files_under(dir);
  const Outcome o = run(args, child);
  EXPECT_EQ(o.exit_code, code) << "signal " << o.signal << "; stderr:\n" << o.err;
  for (const auto& w : words)
    EXPECT_NE(o.err.find(w), std::string::npos) << "no '" << w << "' in:\n" << o.err;
  EXPECT_LT(o.cpu_seconds, 5.0) << o.err;
  EXPECT_EQ(files_under(dir), before) << o.err;
  return o;
}

/// A test's own folder (named after the test): its score files and `labansim run` into `out/`.
struct CaseFolder : ::testing::Test {
  fs::path dir = fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::string score(const std::string& text, const std::string& name = "case.score") {
    write(dir / name, text);
    return (dir / name).string();
  }
  std::vector<std::string> run_args(const std::string& file, std::vector<std::string> more = {}) {
    std::vector<std::string> a{"run", file, "--out", (dir / "out").string()};
    a.insert(a.end(), more.begin(), more.end());
    return a;
  }
};

}  // namespace labansim::hostile
