#include "app/record_input.hpp"

#include "messages/codec.hpp"
#include "network/figure_body.hpp"

namespace labansim::app {

Diagnostics record_error(const std::string& file, std::string message, std::string expected,
                         std::string found) {
  Diagnostics d;
  d.add(Diagnostic{file, {}, std::move(message), std::move(expected), std::move(found), ""});
  return d;
}

Result<LoadedRecord> load_record(const std::string& path) {
  auto opened = actors::RecordReader::open(path);
  if (!opened) return failure(opened.error());
  actors::RecordReader& reader = *opened.value();
  LoadedRecord r;
  r.path = path;
  r.header = reader.header();
  r.scripts.resize(r.header.figures.size());
  r.messages.resize(r.header.figures.size());
  actors::RecordBlock block;
  for (;;) {
    auto more = reader.next(block);
    if (!more) return failure(more.error());
    if (!more.value()) break;
    r.last_cycle = block.cycle;
    for (const auto& m : block.messages) {
      auto d = messages::decode(m.fields, m.type, nullptr, path, reader.offset_of(m.fields));
      if (!d) return failure(d.error());
      r.scripts[block.figure].add(m);
      auto& list = r.messages[block.figure];
      list.push_back(network::ScriptedMessage{m, std::string(m.fields), false});
    }
  }
  for (auto& scripts : r.scripts) scripts.finish();
  return r;
}

RunOptions options_of(const actors::RecordHeader& h, const std::string& out) {
  RunOptions o;
  o.score = h.score_path;
  o.score_text = h.score_text;
  o.rate = static_cast<double>(h.rate_thousandths) / 1000;
  o.bpm = static_cast<double>(h.bpm_thousandths) / 1000;
  o.policy = h.policy;
  o.seed = h.seed;
  o.easing = h.easing;
  o.shape_paths = h.shape_paths;
  o.threads = 1;
  o.out = out;
  return o;
}

Result<void> check_run(const LoadedRecord& r, const PreparedRun& p) {
  const auto& h = r.header;
  if (p.text_hash != h.score_hash)
    return failure(record_error(r.path, "the score's hash does not match the record's",
                                "score hash " + std::to_string(h.score_hash),
                                "hash " + std::to_string(p.text_hash)));
  if (p.program.figures.size() != h.figures.size())
    return failure(record_error(r.path, "the score's figures are not the record's",
                                std::to_string(h.figures.size()) + " figures",
                                std::to_string(p.program.figures.size())));
  for (std::size_t f = 0; f < h.figures.size(); ++f) {
    auto body = network::make_body(p.program.figures[f], p.dir);
    if (!body) return failure(body.error());
    const std::uint64_t hash = actors::body_hash(body.value());
    if (hash != h.figures[f].body_hash)
      return failure(record_error(
          r.path, "figure " + h.figures[f].name + "'s body is not the record's",
          "body hash " + std::to_string(h.figures[f].body_hash), "hash " + std::to_string(hash)));
  }
  return boost::outcome_v2::success();
}

}  // namespace labansim::app
