#include "monitor/scheduler.hpp"

#include <mutex>

namespace labansim::monitor {

Scheduler make_scheduler(std::shared_ptr<const PriorityPolicy> policy, SupportSource supports) {
  struct Cache {
    std::vector<messages::ActivePair> pairs;
    JointSet supporting;
    body::JointName root = body::JointName::center_hip;
    std::vector<std::vector<std::uint32_t>> order;
    bool valid = false;
  };
  // One cache per scheduler; each figure's monitor gets its own scheduler (a copy of this
  // closure shares the cache pointer, so the simulation makes one scheduler per figure).
  auto cache = std::make_shared<Cache>();
  return [policy, cache, supports](const std::vector<messages::ActivePair>& pairs,
                                   const body::BodyDataBase& db) {
    const body::JointName root = db.rooting().root();
    JointSet supporting;
    if (supports) {
      for (body::JointName j : supports(db)) supporting.set(static_cast<std::size_t>(index(j)));
    }
    if (cache->valid && cache->root == root && cache->pairs.size() == pairs.size() &&
        cache->supporting == supporting) {
      bool same = true;
      for (std::size_t i = 0; i < pairs.size() && same; ++i) {
        const auto& a = pairs[i];
        const auto& b = cache->pairs[i];
        same = a.processor == b.processor && a.fixed_end == b.fixed_end &&
               a.augmented_scope_joint == b.augmented_scope_joint && a.local_order == b.local_order;
      }
      if (same) {
        // Same structure, possibly new ids: map the cached order by position.
        std::vector<std::vector<std::uint32_t>> out = cache->order;
        for (auto& g : out) {
          for (auto& id : g) {
            for (std::size_t i = 0; i < pairs.size(); ++i) {
              if (cache->pairs[i].id == id) {
                id = pairs[i].id;
                break;
              }
            }
          }
        }
        cache->pairs = pairs;
        cache->order = out;
        return out;
      }
    }
    std::vector<ScopedInstruction> scoped;
    for (const auto& p : pairs) {
      ScopedInstruction s;
      s.id = static_cast<int>(p.id);
      s.processor = p.processor;
      s.fixed_end = p.fixed_end;
      s.augmented_scope_joint = p.augmented_scope_joint;
      s.local_order = p.local_order;
      scoped.push_back(s);
    }
    const PriorityContext context{db.rooting(), supporting, {}};
    const ExecutionOrder order = policy->order(scoped, context);
    std::vector<std::vector<std::uint32_t>> out;
    for (const auto& g : order.groups) {
      std::vector<std::uint32_t> ids;
      for (int id : g.ids) ids.push_back(static_cast<std::uint32_t>(id));
      out.push_back(std::move(ids));
    }
    *cache = {pairs, supporting, root, out, true};
    return out;
  };
}

}  // namespace labansim::monitor
