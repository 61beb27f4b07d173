// Issue 23, "No leftovers, ever": a run that runs out of memory removes its temporaries and the
// output folder it made, and says what ran out; a run stopped by a signal removes the folder
// it made; output paths are checked before the simulation (not a directory, not one file for
// two outputs, a folder that can be made); a run into a folder removes the temporaries that
// dead processes left there.
#include <string>

#include "hostile_support.hpp"

namespace labansim::hostile {
namespace {

struct Leftovers : CaseFolder {};

TEST_F(Leftovers, RunningOutOfMemoryRemovesEveryTemporaryAndTheFolder) {
  // 1000 figures need about 1.3 GB for their networks; with 512 MB of address space an
  // allocation (a fiber's stack) fails while they are built, after their 1002 temporaries
  // were made (more than the signal handler's 32 slots).
  std::string figures;
  for (int i = 0; i < 1000; ++i)
    figures += "figure f" + std::to_string(i) + " { stream left wrist { null 1 } }\n";
  const auto s = score(figures);
  Child child;
  child.address_space = rlim_t{512} << 20;
  expect_refused(
      dir, {"run", s, "--out", (dir / "out").string(), "--max-memory", "1P", "--max-output", "1P"},
      3, {"out of memory (std::bad_alloc)", "no output written"}, child);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(Leftovers, ASignalRemovesTheFolderTheRunMade) {
  const auto s = score(one_stream("null 3000"));
  const fs::path out = dir / "made" / "out";
  const std::string out_text = out.string();
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(LABANSIM_BINARY, LABANSIM_BINARY, "run", s.c_str(), "--out", out_text.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Its five temporaries (the frames; the BVH and the report with their spools) exist once the
  // simulation runs (at most 60 s).
  auto count = [&] {
    std::error_code ec;
    std::size_t n = 0;
    for (auto it = fs::directory_iterator(out, ec); !ec && it != fs::directory_iterator();
         it.increment(ec))
      ++n;
    return n;
  };
  for (int i = 0; i < 600 && count() < 5; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_EQ(count(), 5u);
  ::kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "it finished before the signal: make the score longer";
  EXPECT_FALSE(fs::exists(dir / "made")) << "a folder the run made is left";
}

TEST_F(Leftovers, FramesPointingAtADirectoryAreRefusedAtOnce) {
  const auto s = score(one_stream("null 1000"));
  fs::create_directories(dir / "taken");
  expect_refused(dir,
                 {"run", s, "--out", (dir / "out").string(), "--frames", (dir / "taken").string()},
                 2, {"taken: error: is a directory, not a file (--frames)"});
}

TEST_F(Leftovers, TwoOutputsOfOneFileAreRefused) {
  const auto s = score(one_stream("null 1"));
  const std::string same = (dir / "same.out").string();
  expect_refused(dir, {"run", s, "--out", (dir / "out").string(), "--frames", same, "--bvh", same},
                 2, {"is the output of both --frames and --bvh"});
  // The same file by another spelling.
  const std::string other = (dir / "out" / ".." / "same.out").string();
  expect_refused(dir,
                 {"run", s, "--out", (dir / "out").string(), "--report", same, "--trace", other}, 2,
                 {"is the output of both --report and --trace"});
}

TEST_F(Leftovers, AFolderThatCannotBeMadeIsRefusedWithItsReason) {
  const auto s = score(one_stream("null 1"));
  write(dir / "plain", "a file, not a folder\n");
  expect_refused(dir, {"run", s, "--out", (dir / "plain" / "out").string()}, 2,
                 {"error: cannot create the output folder: Not a directory"});
}

TEST_F(Leftovers, StaleTemporariesOfDeadProcessesAreRemoved) {
  const auto s = score(one_stream("null 1"));
  // A pid that has ended: a child that exited and was reaped.
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  fs::create_directories(dir / "out");
  const fs::path stale = dir / "out" / ("case.trace.json.tmp-" + std::to_string(dead) + "-3");
  const fs::path live = dir / "out" / ("case.bvh.tmp-" + std::to_string(::getpid()) + "-0");
  write(stale, "half a trace");
  write(live, "a live process's");
  const Outcome o = run({"run", s, "--out", (dir / "out").string()});
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live)) << "a live process's temporary was removed";
  EXPECT_TRUE(fs::exists(dir / "out" / "case.frames.jsonl"));
}

}  // namespace
}  // namespace labansim::hostile
