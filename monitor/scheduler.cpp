#include "monitor/scheduler.hpp"

#include <limits>

#include "actors/log.hpp"

namespace labansim::monitor {
namespace {

// What §5.1's order reads of a pair: all of it but the id (and the kind and query, which the
// policies do not read).
struct PairShape {
  body::JointName processor;
  body::JointName fixed_end;
  body::JointName augmented_scope_joint;
  std::uint8_t local_order;
  bool operator==(const PairShape&) const = default;
};

PairShape shape_of(const messages::ActivePair& p) {
  return {p.processor, p.fixed_end, p.augmented_scope_joint, p.local_order};
}

// A cached order's entry: the position of the pair in the cycle's pairs, or (never for an
// order made from these pairs) an id kept as it is.
constexpr std::uint32_t kKeptId = std::numeric_limits<std::uint32_t>::max();
struct Entry {
  std::uint32_t position = kKeptId;
  std::uint32_t id = 0;
};

// §5.1 at debug level: the order a policy gave, group by group, with why each stands there
// and the heuristics' joints.
void log_order(const PriorityPolicy& policy, const ExecutionOrder& order,
               const PriorityContext& context) {
  static constexpr const char* kStanding[] = {"overlapping maximal", "isolated maximal",
                                              "contained", "by depth"};
  std::string text;
  for (const auto& g : order.groups) {
    text += text.empty() ? "" : "; ";
    text += std::string(body::name(g.processor)) + " (";
    for (std::size_t i = 0; i < g.ids.size(); ++i)
      text += (i ? "," : "") + std::to_string(g.ids[i]);
    text += ") " + std::string(kStanding[static_cast<int>(g.standing)]);
  }
  std::string supports, passive;
  for (int j = 0; j < body::kJointCount; ++j) {
    if (context.supporting_joints.test(static_cast<std::size_t>(j)))
      supports += (supports.empty() ? "" : ",") + std::string(body::name(body::joint_at(j)));
    if (context.passive_contact_points.test(static_cast<std::size_t>(j)))
      passive += (passive.empty() ? "" : ",") + std::string(body::name(body::joint_at(j)));
  }
  actors::log::write(actors::log::Level::debug,
                     "priority (" + std::string(policy.name()) + "): " + text + "; root " +
                         std::string(body::name(context.rooting.root())) +
                         "; heuristic 1 supports [" + supports + "]; heuristic 2 passive [" +
                         passive + "]");
}

}  // namespace

Scheduler make_scheduler(std::shared_ptr<const PriorityPolicy> policy,
                         std::function<ContactContext(const body::BodyDataBase&)> contacts) {
  struct Cache {
    std::vector<PairShape> pairs;
    body::JointName root = body::JointName::center_hip;
    ContactContext contacts;
    /// The order's groups, each as positions in the pairs it was made for.
    std::vector<std::vector<Entry>> order;
    bool valid = false;
    /// Orders asked of this scheduler so far.
    std::uint64_t calls = 0;
  };
  // One cache per scheduler; each figure's monitor gets its own scheduler (a copy of this
  // closure shares the cache pointer, so the simulation makes one scheduler per figure).
  auto cache = std::make_shared<Cache>();
  return [policy, cache, contacts](const std::vector<messages::ActivePair>& pairs,
                                   const body::BodyDataBase& db) {
    const body::JointName root = db.rooting().root();
    const ContactContext now = contacts ? contacts(db) : ContactContext{};
    const std::uint64_t cycle = cache->calls++;
    std::vector<messages::PairIds> out;
    if (cache->valid && !policy->varies_by_cycle() && cache->root == root &&
        cache->pairs.size() == pairs.size() &&
        cache->contacts.supporting_joints == now.supporting_joints &&
        cache->contacts.passive_contact_points == now.passive_contact_points &&
        cache->contacts.delegated_processors == now.delegated_processors) {
      bool same = true;
      for (std::size_t i = 0; i < pairs.size() && same; ++i)
        same = shape_of(pairs[i]) == cache->pairs[i];
      if (same) {
        // Same structure, possibly new ids: the cached order by position (pair ids are unique,
        // so an id's position is the pair's).
        out.reserve(cache->order.size());
        for (const auto& g : cache->order) {
          messages::PairIds& ids = out.emplace_back();
          for (const Entry& e : g)
            ids.push_back(e.position == kKeptId ? e.id : pairs[e.position].id);
        }
        if (actors::log::enabled(actors::log::Level::debug))
          actors::log::write(actors::log::Level::debug,
                             "priority (" + std::string(policy->name()) +
                                 "): the last order, by position (same pairs, root and "
                                 "heuristics' joints)");
        return out;
      }
    }
    std::vector<ScopedInstruction> scoped;
    scoped.reserve(pairs.size());
    for (const auto& p : pairs) {
      ScopedInstruction s;
      s.id = static_cast<int>(p.id);
      s.processor = p.processor;
      s.fixed_end = p.fixed_end;
      s.augmented_scope_joint = p.augmented_scope_joint;
      s.local_order = p.local_order;
      scoped.push_back(s);
    }
    const PriorityContext context{db.rooting(), now.supporting_joints, now.passive_contact_points,
                                  now.delegated_processors, cycle};
    const ExecutionOrder order = policy->order(scoped, context);
    if (actors::log::enabled(actors::log::Level::debug)) log_order(*policy, order, context);
    cache->order.clear();
    for (const auto& g : order.groups) {
      messages::PairIds ids;
      std::vector<Entry> entries;
      for (int id : g.ids) {
        const auto u = static_cast<std::uint32_t>(id);
        ids.push_back(u);
        Entry e{kKeptId, u};
        for (std::size_t i = 0; i < pairs.size(); ++i) {
          if (pairs[i].id == u) {
            e.position = static_cast<std::uint32_t>(i);
            break;
          }
        }
        entries.push_back(e);
      }
      out.push_back(std::move(ids));
      cache->order.push_back(std::move(entries));
    }
    cache->pairs.clear();
    for (const auto& p : pairs) cache->pairs.push_back(shape_of(p));
    cache->root = root;
    cache->contacts = now;
    cache->valid = true;
    return out;
  };
}

}  // namespace labansim::monitor
