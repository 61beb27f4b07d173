#include "app/trace_output.hpp"

#include "actors/record_file.hpp"
#include "exporters/json_text.hpp"
#include "exporters/trace.hpp"
#include "messages/actor_name.hpp"
#include "messages/codec.hpp"

namespace labansim::app {
namespace {

std::string quoted(const std::string& s) {
  std::string out;
  exporters::append_json_string(out, s);
  return out;
}

exporters::TraceOptions options_of(const actors::RecordHeader& h) {
  exporters::TraceOptions o;
  o.microseconds_per_time_unit = 1e6 * messages::to_double(h.seconds_per_unit);
  o.metadata = {{"score", quoted(h.score_path)},
                {"labansim_version", quoted(h.labansim_version)},
                {"policy", quoted(h.policy)},
                {"seed", std::to_string(h.seed)},
                {"easing", quoted(h.easing)},
                {"shape_paths", quoted(h.shape_paths)},
                {"threads", std::to_string(h.threads)},
                {"frame_rate", quoted(messages::to_string(h.frame_rate))},
                {"seconds_per_time_unit", quoted(messages::to_string(h.seconds_per_unit))}};
  return o;
}

}  // namespace

Result<void> write_trace_of_record(const std::string& record, std::ostream& out) {
  auto opened = actors::RecordReader::open(record);
  if (!opened) return failure(opened.error());
  actors::RecordReader& reader = *opened.value();
  const actors::RecordHeader& h = reader.header();
  exporters::TraceWriter w(out, options_of(h));
  actors::RecordBlock block;
  std::uint64_t sequence = 0;
  for (;;) {
    auto more = reader.next(block);
    if (!more) return failure(more.error());
    if (!more.value()) break;
    const std::string& figure = h.figures[block.figure].name;
    for (const auto& m : block.messages) {
      auto decoded =
          messages::decode(m.fields, m.type, nullptr, record, reader.offset_of(m.fields));
      if (!decoded) return failure(decoded.error());
      exporters::MessageRecord sent;
      sent.sequence = sequence++;
      sent.phase = exporters::MessagePhase::sent;
      sent.message = sent.sequence;
      sent.time = m.conversation.time;
      sent.cycle = m.conversation.cycle;
      sent.sender = {figure, messages::actor_name(m.from)};
      sent.receiver = {figure, messages::actor_name(m.to)};
      sent.type = std::string(messages::type_name(decoded.value()));
      messages::append_json(decoded.value(), sent.payload);
      if (m.receipt_order == 0) {
        w.add(std::move(sent));
        continue;
      }
      exporters::MessageRecord receipt = sent;
      receipt.payload.clear();  // on the send's slice, at the flow's other end
      receipt.sequence = sequence++;
      receipt.phase = exporters::MessagePhase::handled;
      receipt.receipt_order = m.receipt_order;
      w.add(std::move(sent));
      w.add(std::move(receipt));
    }
  }
  w.finish();
  return boost::outcome_v2::success();
}

}  // namespace labansim::app
