#include "messages/network.hpp"

#include "messages/stream.hpp"

#include "support/overloaded.hpp"

#include <cstdio>

namespace labansim::messages {
namespace {

std::string num(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.9f", v == 0 ? 0.0 : v);
  return b;
}

std::string vec(const body::Vec3& v) {
  return "[" + num(v.x) + "," + num(v.y) + "," + num(v.z) + "]";
}

std::string q(std::string_view s) { return "\"" + std::string(s) + "\""; }

}  // namespace

std::string_view type_name(const NetworkMessage& m) {
  static constexpr std::string_view names[] = {
      "BeginCycle",   "CycleReport",     "Execute",         "ExecuteDone",
      "Query",        "QueryReply",      "Mutation",        "MutationReply",
      "Stop",         "AttachContact",   "ContactAck",      "ContactQuery",
      "ContactPoint", "ContactProgress", "AchieveContacts", "ProgressionStart",
      "Progress",     "ProgressReport",  "Balance",         "BalanceReport",
      "Dispatch",     "DispatchAck"};
  return names[m.index()];
}

std::string payload_json(const NetworkMessage& m) {
  return std::visit(
      Overloaded{
          [](const BeginCycle& b) {
            return "{\"time\":" + q(to_string(b.time)) + ",\"elapsed\":" + q(to_string(b.elapsed)) +
                   "}";
          },
          [](const CycleReport& r) {
            std::string ids;
            for (const auto& a : r.active) ids += (ids.empty() ? "" : ",") + std::to_string(a.id);
            return "{\"active\":[" + ids + "],\"shortest_delay\":" +
                   (r.shortest_delay ? q(to_string(*r.shortest_delay)) : std::string("null")) +
                   ",\"dormant\":" + (r.dormant ? "true" : "false") + "}";
          },
          [](const Execute& e) {
            std::string ids;
            for (auto i : e.ids) ids += (ids.empty() ? "" : ",") + std::to_string(i);
            return "{\"ids\":[" + ids + "],\"interval\":" + q(to_string(e.interval)) +
                   (e.answer ? ",\"answer\":" + vec(e.answer->position) : std::string()) + "}";
          },
          [](const ExecuteDone& d) {
            return "{\"events\":" + std::to_string(d.events.size()) + "}";
          },
          [](const Query& x) {
            static constexpr std::string_view k[] = {"position",
                                                     "cross",
                                                     "resolve",
                                                     "segment",
                                                     "rooting",
                                                     "relation",
                                                     "resolve_with_position",
                                                     "point",
                                                     "snapshot"};
            return "{\"kind\":" + q(k[static_cast<int>(x.kind)]) +
                   ",\"joint\":" + q(body::name(x.joint)) +
                   ",\"segment\":" + q(body::name(x.segment)) + "}";
          },
          [](const QueryReply& r) { return "{\"vector\":" + vec(r.vector) + "}"; },
          [](const Mutation& x) {
            static constexpr std::string_view k[] = {"MOVE", "ROTATE", "TWIST",
                                                     "BEND", "FORBID", "SEQUENCE"};
            return "{\"primitive\":" + q(k[static_cast<int>(x.kind)]) +
                   ",\"joint\":" + q(body::name(x.joint)) + ",\"other\":" + q(body::name(x.other)) +
                   ",\"vector\":" + vec(x.vector) + ",\"amount\":" + num(x.amount) + "}";
          },
          [](const MutationReply& r) {
            return "{\"completed\":" + std::string(r.result.completed ? "true" : "false") +
                   ",\"residual\":" + num(r.result.residual) + "}";
          },
          [](const Stop&) { return std::string("{}"); },
          [](const AttachContact& a) {
            return "{\"block\":" + std::to_string(a.block) +
                   ",\"place\":" + std::to_string(a.place) + ",\"pair\":" + std::to_string(a.pair) +
                   ",\"at\":" + q(to_string(a.at)) +
                   ",\"duration_interval\":" + q(to_string(a.duration_interval)) +
                   ",\"generated\":" + q(to_string(a.generated)) + "}";
          },
          [](const ContactAck& a) {
            return "{\"pair\":" + (a.pair ? std::to_string(a.pair->id) : std::string("null")) + "}";
          },
          [](const ContactQuery& c) {
            return "{\"block\":" + std::to_string(c.block) +
                   ",\"place\":" + std::to_string(c.place) + ",\"from\":" + vec(c.from) + "}";
          },
          [](const ContactPoint& c) {
            return "{\"point\":" + vec(c.point) + ",\"last\":" + (c.last ? "true" : "false") +
                   (c.addressing ? ",\"addressing\":true" : "") + "}";
          },
          [](const ContactProgress& c) {
            return "{\"block\":" + std::to_string(c.block) +
                   ",\"place\":" + std::to_string(c.place) +
                   ",\"current_distance\":" + num(c.current_distance) +
                   ",\"influence\":" + num(c.influence) +
                   ",\"displacement\":" + vec(c.displacement) +
                   (c.facing_left ? ",\"facing_left\":" + num(*c.facing_left) : std::string()) +
                   (c.facing_limit ? ",\"facing_limit\":" + q(body::name(c.facing_limit->joint))
                                   : std::string()) +
                   "}";
          },
          [](const AchieveContacts& a) {
            return "{\"interval\":" + q(to_string(a.interval)) + "}";
          },
          [](const ProgressionStart& p) { return "{\"time\":" + q(to_string(p.time)) + "}"; },
          [](const Progress& p) {
            return "{\"time\":" + q(to_string(p.time)) +
                   ",\"interval\":" + q(to_string(p.interval)) + "}";
          },
          [](const ProgressReport& r) {
            std::string c;
            for (const auto& g : r.contacts) {
              static constexpr std::string_view parts[] = {"heel", "sole", "toe"};
              c += (c.empty() ? "" : ",") + std::string("{\"action\":") +
                   q(g.action == GeneratedContact::Action::make ? "make" : "release") +
                   ",\"joint\":" + q(body::name(g.joint)) +
                   ",\"part\":" + q(parts[static_cast<int>(g.part)]) +
                   ",\"at\":" + q(to_string(g.at)) + "}";
            }
            // The dispatches only when there are some.
            const std::string d = r.dispatches.empty()
                                      ? std::string()
                                      : ",\"dispatches\":" + std::to_string(r.dispatches.size());
            return "{\"events\":" + std::to_string(r.events.size()) + ",\"contacts\":[" + c + "]" +
                   d + "}";
          },
          [](const Balance& b) {
            return "{\"time\":" + q(to_string(b.time)) +
                   ",\"supports\":" + std::to_string(b.supports.size()) + "}";
          },
          [](const BalanceReport& r) {
            return "{\"adjusted\":" + std::string(r.adjusted ? "true" : "false") +
                   ",\"shift\":" + vec(r.shift) + "}";
          },
          [](const Dispatch& d) {
            return "{\"processor\":" + q(body::name(d.processor)) +
                   ",\"start\":" + q(to_string(d.start)) +
                   ",\"instruction\":" + q(summary(d.instruction)) + "}";
          },
          [](const DispatchAck& a) {
            return "{\"in_time\":" + std::string(a.in_time ? "true" : "false") + "}";
          }},
      m);
}

}  // namespace labansim::messages
