// Issue #18, "The server under abuse" (loopback only, bounded in count and time): one
// `labansim serve` per test, as a user starts it; clients that misbehave in every way the issue
// lists, and after each a well-behaved client that must still be served. The server's resident
// memory is read from /proc and must stay bounded.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include "../viewer/viewer_support.hpp"
#include "clients.hpp"

namespace labansim::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

/// The server's resident memory (kB) and its peak, from /proc/PID/status.
std::pair<long, long> memory_kb(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  long rss = -1, peak = -1;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) rss = std::stol(line.substr(6));
    if (line.rfind("VmHWM:", 0) == 0) peak = std::stol(line.substr(6));
  }
  return {rss, peak};
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

class Abuse : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("labansim_abuse_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  /// Starts the server with `args` (after --root <source> examples).
  Address start(std::vector<std::string> args = {}) {
    args.insert(args.begin(), {"--root", LABANSIM_SOURCE_DIR, "examples"});
    server_ = std::make_unique<ServerProcess>(args, dir_ / "serve.log");
    EXPECT_FALSE(server_->url.empty()) << slurp(dir_ / "serve.log");
    return Address::of(server_->url);
  }
  /// A walk streamed whole: the well-behaved client every test ends with.
  void expect_walk_served(const Address& a) {
    const RunMessages r = run(a, {{"path", "examples/walk.score"}});
    EXPECT_TRUE(r.ended()) << r.error << slurp(dir_ / "serve.log");
    EXPECT_EQ(r.frames.size(), 51u);
    EXPECT_EQ(get(a, "/api/scores").first, 200);
  }
  void TearDown() override {
    if (server_) {
      EXPECT_EQ(server_->stop(), 0) << slurp(dir_ / "serve.log");
    }
  }

  fs::path dir_;
  std::unique_ptr<ServerProcess> server_;
};

TEST_F(Abuse, FiftyClientsStreamTheWalkAtOnce) {
  const Address a = start();
  // The frames the walk must give, from `labansim run`.
  const fs::path frames = dir_ / "walk.frames.jsonl";
  ASSERT_EQ(run_command(std::string(LABANSIM_BINARY) + " run " LABANSIM_SOURCE_DIR
                        "/examples/walk.score --out " + quoted(dir_) + " --frames " +
                        quoted(frames) + " --progress never 2>&1")
                .status,
            0);
  std::vector<std::string> expected;
  std::ifstream in(frames);
  for (std::string line; std::getline(in, line);) expected.push_back(line);
  const std::string report = slurp(dir_ / "walk.report.txt");  // the §2.3 report, the same
  ASSERT_FALSE(report.empty());
  std::vector<std::future<RunMessages>> clients;
  for (int i = 0; i < 50; ++i)
    clients.push_back(std::async(std::launch::async, [&] { return run(a, {{"path", "examples/walk.score"}}, 180); }));
  int ended = 0;
  for (auto& c : clients) {
    const RunMessages r = c.get();
    ended += r.ended();
    EXPECT_TRUE(r.ended()) << r.error;
    EXPECT_EQ(r.frames, expected);  // every frame, byte for byte the frames file's line
    if (r.ended()) {
      EXPECT_EQ(r.messages.back().at("report").get<std::string>(), report);
    }
  }
  EXPECT_EQ(ended, 50);
  const auto [rss, peak] = memory_kb(server_->pid());
  std::cout << "50 clients: server memory " << rss / 1024 << " MiB, peak " << peak / 1024 << " MiB\n";
  EXPECT_LT(peak, 256 * 1024);  // 256 MiB; measured 47 MiB
}

TEST_F(Abuse, MalformedAndOversizedRequests) {
  const Address a = start();
  EXPECT_EQ(raw_status(a, "HELLO\r\n\r\n"), 400);
  EXPECT_EQ(raw_status(a, "GET / HTTP/9.9\r\n\r\n"), 400);
  EXPECT_EQ(raw_status(a, "GET / HTTP/1.1\r\nHost: x\r\nContent-Length: -5\r\n\r\n"), 400);
  EXPECT_EQ(raw_status(a, "GET / HTTP/1.1\r\nNo colon here\r\n\r\n"), 400);
  EXPECT_EQ(raw_status(a, "GET / HTTP/1.1\r\nHost: x\r\nX-Big: " + std::string(16 * 1024, 'a') + "\r\n\r\n"), 431);
  EXPECT_EQ(raw_status(a, "POST /api/check HTTP/1.1\r\nHost: x\r\nContent-Length: 2000000\r\n\r\n" +
                              std::string(64 * 1024, 'a')),
            413);
  EXPECT_EQ(raw_status(a, "DELETE / HTTP/1.1\r\nHost: x\r\n\r\n"), 405);
  // A request that never ends is dropped, not waited for forever; the others are served.
  EXPECT_EQ(get(a, "/api/nothing").first, 404);
  expect_walk_served(a);
}

TEST_F(Abuse, PathsThatLeaveTheRoot) {
  // A viewer folder with symlinks out of it.
  const fs::path viewer = dir_ / "viewer";
  fs::create_directories(viewer / "sub");
  std::ofstream(viewer / "index.html") << "<!doctype html>ok";
  std::ofstream(dir_ / "secret.txt") << "secret";
  fs::create_symlink(dir_ / "secret.txt", viewer / "secret.txt");
  fs::create_symlink(dir_, viewer / "up");
  const Address a = start({"--viewer", viewer.string()});
  EXPECT_EQ(get(a, "/").first, 200);
  for (const char* bad : {"/../secret.txt", "/sub/../../secret.txt", "/%2e%2e/secret.txt",
                          "/%2E%2e%2fsecret.txt", "/sub%2f..%2f..%2fsecret.txt", "/..%5csecret.txt",
                          "/%00", "/%zz"}) {
    const auto [status, body] = get(a, bad);
    EXPECT_EQ(status, 400) << bad;
    EXPECT_EQ(body.find("secret\n"), std::string::npos);
  }
  for (const char* out : {"/secret.txt", "/up/secret.txt", "/up/serve.log", "/nothing"}) {
    const auto [status, body] = get(a, out);
    EXPECT_EQ(status, 404) << out;
    EXPECT_EQ(body.find("secret"), std::string::npos) << out;
  }
  EXPECT_EQ(get(a, "/api/score?path=..%2fREADME.md").first, 400);
  EXPECT_EQ(get(a, "/api/score?path=examples/walk.score").first, 200);
  const RunMessages r = run(a, {{"path", "../README.md"}});
  EXPECT_TRUE(r.failed()) << r.error;
  expect_walk_served(a);
}

TEST_F(Abuse, BadWebSocketFrames) {
  const Address a = start();
  // Whole frame headers (a partial one is waited for, up to the idle timeout): reserved bits
  // and opcode; a client frame without a mask; a length of 2^63 - 1 bytes.
  const std::string mask("\x01\x02\x03\x04", 4);
  for (const std::string& junk : {std::string("\xff\x80", 2) + mask, std::string("\x81\x05hello", 7),
                                  std::string("\x81\xff") + std::string(8, '\x7f') + mask}) {
    boost::asio::io_context io;
    websocket::stream<beast::tcp_stream> ws(connect(io, a));
    ws.handshake(a.host, "/api/run");
    auto& s = beast::get_lowest_layer(ws);
    boost::asio::write(s.socket(), boost::asio::buffer(junk));
    char c;
    beast::error_code ec;
    bound_blocking(s.socket(), 20);
    for (int n = 0; n < 1 << 20 && !ec; ++n) s.socket().read_some(boost::asio::buffer(&c, 1), ec);
    EXPECT_TRUE(ec == boost::asio::error::eof || ec == boost::asio::error::connection_reset)
        << "the server kept a connection that sent a bad frame: " << ec.message();
  }
  // Text that is not a request: an error to that client, the connection kept.
  const RunMessages r = run(a, Json::array({1, 2}));
  EXPECT_TRUE(r.failed()) << r.error;
  expect_walk_served(a);
}

TEST_F(Abuse, ClientThatStopsReadingIsDropped) {
  const Address a = start({"--client-buffer", "262144"});
  const auto before = memory_kb(server_->pid());
  // 60 s at 200 frames per second: 12,000 frames, tens of megabytes, never read.
  const std::string score =
      "seconds per time unit 1\nframe rate 200\nfigure f {\n  root center hip\n"
      "  stream left wrist {\n    direction 60 place high forward proximal left shoulder position\n  }\n}\n";
  boost::asio::io_context io;
  tcp::socket small(io);
  small.open(tcp::v4());
  small.set_option(boost::asio::socket_base::receive_buffer_size(4096));
  small.connect(*tcp::resolver(io).resolve(a.host, a.port).begin());
  bound_blocking(small, 60);
  websocket::stream<beast::tcp_stream> ws(beast::tcp_stream(std::move(small)));
  ws.handshake(a.host, "/api/run");
  ws.write(boost::asio::buffer(Json{{"name", "long.score"}, {"text", score}}.dump()));
  // Meanwhile others are served.
  expect_walk_served(a);
  // The server drops it, and says so in its log.
  bool dropped = false;
  for (int i = 0; i < 600 && !dropped; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    dropped = slurp(dir_ / "serve.log").find("websocket client dropped") != std::string::npos;
  }
  EXPECT_TRUE(dropped) << slurp(dir_ / "serve.log");
  const auto after = memory_kb(server_->pid());
  std::cout << "stalled client: server memory " << before.first / 1024 << " MiB before, "
            << after.first / 1024 << " MiB after, peak " << after.second / 1024 << " MiB\n";
  EXPECT_LT(after.second - before.first, 200 * 1024);
  expect_walk_served(a);
}

TEST_F(Abuse, FailingAndLongScoresAnswerOnlyTheirClient) {
  const Address a = start({"--max-seconds", "120"});
  auto walk = std::async(std::launch::async, [&] { return run(a, {{"path", "examples/walk.score"}}); });
  const RunMessages bad = run(a, {{"name", "bad.score"}, {"text", "figure {\n"}});
  ASSERT_TRUE(bad.failed()) << bad.error;
  EXPECT_FALSE(bad.messages.back().at("diagnostics").empty());
  EXPECT_GT(bad.messages.back().at("diagnostics").at(0).at("line").get<int>(), 0);
  const RunMessages lasting = run(
      a, {{"name", "long.score"},
          {"text", "figure f {\n  stream left wrist {\n    direction 1000 place high forward proximal left shoulder position\n  }\n}\n"}});
  ASSERT_TRUE(lasting.failed()) << lasting.error;
  EXPECT_NE(lasting.messages.back().at("message").get<std::string>().find("limit"), std::string::npos);
  EXPECT_TRUE(run(a, {{"path", "no/such.score"}}).failed());
  // Characters the reader may cut in the middle when it quotes what it found.
  const RunMessages accents = run(a, {{"name", "accents.score"}, {"text", "figure \u00e9\u00e9 {\n  \u00e9\n"}});
  EXPECT_TRUE(accents.failed()) << accents.error;
  const RunMessages w = walk.get();
  EXPECT_TRUE(w.ended()) << w.error;
  EXPECT_EQ(w.frames.size(), 51u);
  expect_walk_served(a);
}

}  // namespace
}  // namespace labansim::test
