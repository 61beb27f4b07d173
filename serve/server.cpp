#include <boost/asio/ip/address.hpp>
#include <spdlog/spdlog.h>

#include "serve/state.hpp"

namespace labansim::serve {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

void accept_next(const std::shared_ptr<Server::State>& state) {
  state->acceptor.async_accept(
      [weak = std::weak_ptr<Server::State>(state)](boost::system::error_code ec, tcp::socket s) {
        auto state = weak.lock();
        if (!state || state->stopping) return;
        if (ec) {
          spdlog::warn("accept: {}", ec.message());
        } else if (state->connections >= state->options.max_connections) {
          spdlog::warn("connection refused: {} open connections, the limit", state->connections);
        } else {
          start_http_session(state, std::move(s));
        }
        accept_next(state);
      });
}

}  // namespace

Server::State::State(asio::io_context& io_, ServerOptions o)
    : options(std::move(o)),
      viewer(std::filesystem::canonical(options.viewer)),
      root(std::filesystem::canonical(options.root)),
      io(io_),
      acceptor(io_),
      pool(static_cast<std::size_t>(std::max(1, options.workers))) {}

Server::Server(asio::io_context& io, ServerOptions options)
    : state_(std::make_shared<State>(io, std::move(options))) {
  const tcp::endpoint at(asio::ip::make_address(state_->options.host), state_->options.port);
  state_->acceptor.open(at.protocol());
  state_->acceptor.set_option(asio::socket_base::reuse_address(true));
  state_->acceptor.bind(at);
  state_->acceptor.listen();
  accept_next(state_);
}

Server::~Server() {
  stop();
  state_->pool.join();
}

tcp::endpoint Server::endpoint() const { return state_->acceptor.local_endpoint(); }

void Server::stop() {
  if (state_->stopping.exchange(true)) return;
  boost::system::error_code ec;
  state_->acceptor.close(ec);
}

}  // namespace labansim::serve
