// The plain HTTP routes of serve/server.hpp: pure functions of the request and the server's
// folders (no I/O but reading files).
#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "frontends/read_program.hpp"
#include "serve/paths.hpp"
#include "serve/state.hpp"

namespace labansim::serve {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

bool is_score(const fs::path& p) { return p.extension() == ".score" || p.extension() == ".lbn"; }

/// The scores to list: the options' entries (folders searched), relative to the root, sorted.
std::vector<std::string> list_scores(const Server::State& state) {
  std::vector<std::string> out;
  std::vector<std::string> entries = state.options.scores;
  if (entries.empty()) entries.emplace_back(".");
  for (const auto& entry : entries) {
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(state.root / entry, ec);
    if (ec) continue;
    auto add = [&](const fs::path& f) {
      const Lookup l = look_up(state.root, fs::relative(f, state.root, ec).generic_string());
      if (l.status == Lookup::Status::found) out.push_back(fs::relative(l.file, state.root).generic_string());
    };
    if (fs::is_directory(p, ec)) {
      for (fs::recursive_directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file(ec) && is_score(it->path())) add(it->path());
      }
    } else {
      add(p);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Response with_body(const Request& req, std::string_view type, std::string body) {
  Response res(http::status::ok, req.version());
  res.set(http::field::content_type, beast_view(type));
  res.set(http::field::cache_control, "no-store");
  res.keep_alive(req.keep_alive());
  res.body() = req.method() == http::verb::head ? std::string() : std::move(body);
  res.prepare_payload();
  return res;
}

Response file_response(const Request& req, const fs::path& root, const std::string& path) {
  const Lookup l = look_up(root, path);
  if (l.status == Lookup::Status::bad_request)
    return text_response(http::status::bad_request, "bad path", req.version(), false);
  if (l.status == Lookup::Status::not_found)
    return text_response(http::status::not_found, "not found", req.version(), req.keep_alive());
  return with_body(req, mime_type(l.file), slurp(l.file));
}

Json check(const std::string& text) {
  Json diagnostics = Json::array();
  auto reading = frontends::read_program("posted.score", text);
  if (!reading) {
    for (const auto& d : reading.error().items()) {
      diagnostics.push_back({{"line", d.position.line},
                             {"column", d.position.column},
                             {"message", d.message},
                             {"expected", d.expected},
                             {"found", d.found}});
    }
  }
  return {{"diagnostics", diagnostics}};
}

}  // namespace

Response text_response(http::status status, const std::string& text, unsigned version,
                       bool keep_alive) {
  Response res(status, version);
  res.set(http::field::content_type, "text/plain; charset=utf-8");
  res.keep_alive(keep_alive);
  res.body() = text + "\n";
  res.prepare_payload();
  return res;
}

Response respond(const Server::State& state, const Request& req) {
  const auto path = target_path(std_view(req.target()));
  if (!path || req.target().empty() || req.target().front() != '/')
    return text_response(http::status::bad_request, "bad target", req.version(), false);
  const bool get = req.method() == http::verb::get || req.method() == http::verb::head;
  if (*path == "/api/check") {
    if (req.method() != http::verb::post)
      return text_response(http::status::method_not_allowed, "POST a score", req.version(),
                           req.keep_alive());
    return with_body(req, "application/json", check(req.body()).dump(-1, ' ', false, Json::error_handler_t::replace));
  }
  if (!get)
    return text_response(http::status::method_not_allowed, "GET or HEAD", req.version(),
                         req.keep_alive());
  if (*path == "/api/scores")
    return with_body(req, "application/json", Json{{"scores", list_scores(state)}}.dump(-1, ' ', false, Json::error_handler_t::replace));
  if (*path == "/api/score") {
    const auto score = query_parameter(std_view(req.target()), "path");
    if (!score) return text_response(http::status::bad_request, "path?", req.version(), false);
    return file_response(req, state.root, *score);
  }
  if (path->rfind("/api/", 0) == 0)
    return text_response(http::status::not_found, "no such API", req.version(), req.keep_alive());
  return file_response(req, state.viewer, *path);
}

}  // namespace labansim::serve
