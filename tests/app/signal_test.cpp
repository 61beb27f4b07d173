// A run stopped by a signal (Ctrl-C, a timeout's SIGTERM) leaves no file behind: neither an
// output nor its temporary (exporters/temporaries.hpp), and it dies of that signal.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "tests/app/cli_support.hpp"

namespace {

namespace fs = std::filesystem;

std::size_t count_files(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
  return n;
}

void expect_nothing_left(int sig, const std::string& name) {
  const fs::path dir = labansim::test::fresh_dir(name);
  fs::create_directories(dir / "out");
  // A score long enough to be running when the signal comes (3000 units of a null at 25 fps).
  { std::ofstream(dir / "long.score") << "figure a { stream left wrist { null 3000 } }\n"; }
  const std::string score = (dir / "long.score").string(), out = (dir / "out").string();
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(LABANSIM_BINARY, LABANSIM_BINARY, "run", score.c_str(), "--out", out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait (at most 60 s) until its outputs' temporaries exist (the frames, and the BVH and the
  // report with their spools), then stop it.
  for (int i = 0; i < 600 && count_files(dir / "out") < 5; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(count_files(dir / "out"), 5u);
  ::kill(pid, sig);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "it finished before the signal: make the score longer";
  EXPECT_EQ(WTERMSIG(status), sig);
  for (const auto& e : fs::directory_iterator(dir / "out")) ADD_FAILURE() << "left: " << e.path();
}

TEST(RunSignals, ATerminatedRunLeavesNoFile) { expect_nothing_left(SIGTERM, "sigterm"); }

TEST(RunSignals, AnInterruptedRunLeavesNoFile) { expect_nothing_left(SIGINT, "sigint"); }

}  // namespace
