// One WebSocket client of /api/run (serve/server.hpp): it asks for runs, one at a time; each
// run is simulated on the worker pool (serve/run_job.hpp) and its messages come back to this
// session on the I/O thread, queued and written in order. A client that lets more than
// `client_buffer` bytes wait (it stopped reading) is dropped and its run sends nothing more.
#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <deque>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "serve/paths.hpp"
#include "serve/state.hpp"

namespace labansim::serve {
namespace {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace asio = boost::asio;
using Json = nlohmann::json;

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(std::shared_ptr<Server::State> state, beast::tcp_stream stream)
      : state_(std::move(state)), ws_(std::move(stream)) {
    ++state_->connections;
  }
  ~WsSession() {
    --state_->connections;
    *cancelled_ = true;
  }

  void accept(Request req) {
    auto timeouts = websocket::stream_base::timeout::suggested(beast::role_type::server);
    timeouts.idle_timeout = state_->options.timeout;
    // A peer that broke the protocol gets this long to answer the close (choice: loopback
    // peers answer at once; the suggested 30 s would hold a broken connection).
    timeouts.handshake_timeout = std::chrono::seconds(5);
    ws_.set_option(timeouts);
    ws_.read_message_max(state_->options.run.max_text_bytes + 4096);
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return spdlog::warn("websocket handshake: {}", ec.message());
      self->read();
    });
  }

  /// Queues one message (I/O thread). A frame that finds more than `client_buffer` bytes
  /// waiting drops the client (it stopped reading); the other messages, one or two per run,
  /// are always queued.
  void queue(std::string message) {
    if (dropped_ || state_->stopping) return;
    const bool frame = message.rfind("{\"type\":\"frame\"", 0) == 0;
    queued_bytes_ += message.size();
    outbox_.push_back(std::move(message));
    if (frame && queued_bytes_ > state_->options.client_buffer) {
      spdlog::warn("websocket client dropped: {} bytes waiting, the limit is {}", queued_bytes_,
                   state_->options.client_buffer);
      return drop();
    }
    if (!writing_) write();
  }

  /// The run's messages have all been queued.
  void run_finished() { running_ = false; }

 private:
  void read() {
    ws_.async_read(inbox_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      self->on_read(ec);
    });
  }

  void on_read(beast::error_code ec) {
    if (ec) {
      if (ec != websocket::error::closed && ec != asio::error::operation_aborted)
        spdlog::warn("websocket read: {}", ec.message());
      return drop();
    }
    const std::string text = beast::buffers_to_string(inbox_.data());
    inbox_.consume(inbox_.size());
    start_run(text);
    read();
  }

  /// Starts the run `text` asks for, or answers why not.
  void start_run(const std::string& text) {
    const Json request = Json::parse(text, nullptr, false);
    if (running_) return queue(error_message("a run is in progress on this connection"));
    if (!request.is_object()) return queue(error_message("the request is not a JSON object"));
    std::string name, score, dir = state_->root.string();
    if (request.contains("path") && request["path"].is_string()) {
      const Lookup l = look_up(state_->root, request["path"].get<std::string>());
      if (l.status != Lookup::Status::found)
        return queue(error_message(request["path"].get<std::string>() + ": no such score"));
      name = std::filesystem::relative(l.file, state_->root).generic_string();
      dir = l.file.parent_path().string();
      std::ifstream in(l.file, std::ios::binary);
      score.assign(std::istreambuf_iterator<char>(in), {});
    } else if (request.contains("text") && request["text"].is_string()) {
      name = request.contains("name") && request["name"].is_string()
                 ? request["name"].get<std::string>()
                 : "posted.score";
      if (name.empty() || name.find('/') != std::string::npos) name = "posted.score";
      score = request["text"].get<std::string>();
    } else {
      return queue(error_message("the request names no \"path\" and has no \"text\""));
    }
    running_ = true;
    spdlog::info("run {} ({} bytes)", name, score.size());
    const auto began = std::chrono::steady_clock::now();
    asio::post(state_->pool, [weak = weak_from_this(), state = state_, cancelled = cancelled_,
                              name, score, dir, began] {
      RunSink sink;
      auto& io = state->io;
      bool first = true;
      sink.send = [&io, weak, began, &first, &name](std::string m) {
        if (first && m.rfind("{\"type\":\"frame\"", 0) == 0) {
          first = false;
          const std::chrono::duration<double, std::milli> ms = std::chrono::steady_clock::now() - began;
          spdlog::info("run {}: first frame {:.1f} ms after the request", name, ms.count());
        }
        asio::post(io, [weak, m = std::move(m)]() mutable {
          if (auto s = weak.lock()) s->queue(std::move(m));
        });
      };
      sink.cancelled = [&] { return cancelled->load() || state->stopping.load(); };
      sink.report = state->options.report;
      try {
        run_score(name, score, dir, state->options.run, sink);
      } catch (const std::exception& e) {  // a bug, not bad input: that client's run ends
        spdlog::error("run {}: {}", name, e.what());
        sink.send(error_message(name + ": internal error: " + e.what()));
      }
      asio::post(io, [weak] {
        if (auto s = weak.lock()) s->run_finished();
      });
    });
  }

  void write() {
    writing_ = true;
    ws_.text(true);
    ws_.async_write(asio::buffer(outbox_.front()),
                    [self = shared_from_this()](beast::error_code ec, std::size_t) {
                      self->writing_ = false;
                      if (ec || self->dropped_) {
                        self->outbox_.clear();
                        return self->drop();
                      }
                      self->queued_bytes_ -= self->outbox_.front().size();
                      self->outbox_.pop_front();
                      if (!self->outbox_.empty()) self->write();
                    });
  }

  /// Ends the connection: the run sends nothing more, the socket closes.
  void drop() {
    if (dropped_) return;
    dropped_ = true;
    *cancelled_ = true;
    if (!writing_) outbox_.clear();  // else the write's handler does, when it ends
    beast::get_lowest_layer(ws_).close();
  }

  std::shared_ptr<Server::State> state_;
  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer inbox_;
  std::deque<std::string> outbox_;
  std::size_t queued_bytes_ = 0;
  bool running_ = false;
  bool writing_ = false;
  bool dropped_ = false;
  std::shared_ptr<std::atomic<bool>> cancelled_ = std::make_shared<std::atomic<bool>>(false);
};

}  // namespace

void start_ws_session(std::shared_ptr<Server::State> state, beast::tcp_stream stream,
                      Request request) {
  std::make_shared<WsSession>(std::move(state), std::move(stream))->accept(std::move(request));
}

}  // namespace labansim::serve
