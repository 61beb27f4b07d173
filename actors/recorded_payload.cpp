#include "actors/recorded_payload.hpp"

#include <type_traits>
#include <utility>

namespace labansim::actors {
namespace {

using messages::NetworkMessage;

template <std::size_t... I>
NetworkMessage default_of(std::size_t index, std::index_sequence<I...>) {
  NetworkMessage m;
  ((index == I ? (void)m.emplace<I>() : (void)0), ...);
  return m;
}

NetworkMessage default_of(std::size_t index) {
  return default_of(index, std::make_index_sequence<std::variant_size_v<NetworkMessage>>{});
}

template <typename Items>
void keep_ids(const Items& items, RecordedPayload& p, RecordedLists& lists) {
  using T = typename Items::value_type;
  p.list_begin = static_cast<std::uint32_t>(lists.ids.size());
  p.list_size = static_cast<std::uint32_t>(items.size());
  for (const auto& i : items) {
    if constexpr (std::is_same_v<T, std::uint32_t>) {
      lists.ids.push_back(i);
    } else {
      lists.ids.push_back(i.id);
    }
  }
}

}  // namespace

RecordedPayload recorded_payload(const NetworkMessage& m, RecordedLists& lists) {
  RecordedPayload p;
  p.type = static_cast<std::uint8_t>(m.index());
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, messages::BeginCycle>) {
          p.r1 = x.time;
          p.r2 = x.elapsed;
        } else if constexpr (std::is_same_v<T, messages::CycleReport>) {
          keep_ids(x.active, p, lists);
          p.has_r1 = x.shortest_delay.has_value();
          if (x.shortest_delay) p.r1 = *x.shortest_delay;
          p.flag = x.dormant;
        } else if constexpr (std::is_same_v<T, messages::Execute>) {
          keep_ids(x.ids, p, lists);
          p.r1 = x.interval;
          p.flag = x.answer.has_value();
          if (x.answer) p.vector = x.answer->position;
        } else if constexpr (std::is_same_v<T, messages::ExecuteDone>) {
          p.list_size = static_cast<std::uint32_t>(x.events.size());
        } else if constexpr (std::is_same_v<T, messages::Query>) {
          p.kind = static_cast<std::uint8_t>(x.kind);
          p.first = static_cast<std::uint8_t>(x.joint);
          p.second = static_cast<std::uint8_t>(x.segment);
        } else if constexpr (std::is_same_v<T, messages::QueryReply>) {
          p.vector = x.vector;
        } else if constexpr (std::is_same_v<T, messages::Mutation>) {
          p.kind = static_cast<std::uint8_t>(x.kind);
          p.first = static_cast<std::uint8_t>(x.joint);
          p.second = static_cast<std::uint8_t>(x.other);
          p.vector = x.vector;
          p.amount = x.amount;
        } else if constexpr (std::is_same_v<T, messages::MutationReply>) {
          p.flag = x.result.completed;
          p.amount = x.result.residual;
        } else if constexpr (!std::is_same_v<T, messages::Stop>) {
          p.formatted = true;
          p.list_begin = static_cast<std::uint32_t>(lists.texts.size());
          lists.texts.push_back(messages::payload_json(m));
        }
      },
      m);
  return p;
}

std::string_view recorded_type(const RecordedPayload& p) {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> out;
    for (std::size_t i = 0; i < std::variant_size_v<NetworkMessage>; ++i)
      out.push_back(messages::type_name(default_of(i)));
    return out;
  }();
  return names[p.type];
}

std::string recorded_json(const RecordedPayload& p, const RecordedLists& lists) {
  if (p.formatted) return lists.texts[p.list_begin];
  // The message again, with the fields payload_json prints.
  NetworkMessage m = default_of(p.type);
  const auto ids = [&] {
    return std::vector<std::uint32_t>(lists.ids.begin() + p.list_begin,
                                      lists.ids.begin() + p.list_begin + p.list_size);
  };
  std::visit(
      [&](auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, messages::BeginCycle>) {
          x.time = p.r1;
          x.elapsed = p.r2;
        } else if constexpr (std::is_same_v<T, messages::CycleReport>) {
          for (std::uint32_t id : ids()) {
            messages::ActivePair a;
            a.id = id;
            x.active.push_back(a);
          }
          if (p.has_r1) x.shortest_delay = p.r1;
          x.dormant = p.flag;
        } else if constexpr (std::is_same_v<T, messages::Execute>) {
          const auto v = ids();
          x.ids.assign(v.begin(), v.end());
          x.interval = p.r1;
          if (p.flag) x.answer = messages::StepAnswer{true, {}, body::Mat3(1.0), p.vector, {}};
        } else if constexpr (std::is_same_v<T, messages::ExecuteDone>) {
          x.events.resize(p.list_size);
        } else if constexpr (std::is_same_v<T, messages::Query>) {
          x.kind = static_cast<messages::Query::Kind>(p.kind);
          x.joint = static_cast<body::JointName>(p.first);
          x.segment = static_cast<body::SegmentName>(p.second);
        } else if constexpr (std::is_same_v<T, messages::QueryReply>) {
          x.vector = p.vector;
        } else if constexpr (std::is_same_v<T, messages::Mutation>) {
          x.kind = static_cast<messages::Mutation::Kind>(p.kind);
          x.joint = static_cast<body::JointName>(p.first);
          x.other = static_cast<body::JointName>(p.second);
          x.vector = p.vector;
          x.amount = p.amount;
        } else if constexpr (std::is_same_v<T, messages::MutationReply>) {
          x.result.completed = p.flag;
          x.result.residual = p.amount;
        }
      },
      m);
  return messages::payload_json(m);
}

}  // namespace labansim::actors
