#pragma once
// The field list of every typed message of the network (messages/network.hpp) and of every
// type they hold, for the one codec of the record (messages/codec.hpp): `describe(a, value)`
// calls `a(name, field)` for each field in declaration order. An archive (codec.cpp: the binary
// writer and reader, the JSON writer) gives the fields their encoding; the lists are the only
// place that names them, so the binary record, `labansim record print` and the trace's args
// cannot disagree. Two fields are not plain data: a QueryReply's segment and snapshot, which
// the archives handle as the state they share with the figure's standard body (`a.segment`,
// `a.snapshot`; docs/record.md "QueryReply").
#include "messages/network.hpp"
#include "messages/stream.hpp"

namespace labansim::messages::codec {

// --- body ----------------------------------------------------------------------------------
template <class A>
void describe(A& a, body::LimitHit& m) {
  a("kind", m.kind);
  a("segment", m.segment);
  a("joint", m.joint);
}
template <class A>
void describe(A& a, body::PrimitiveResult& m) {
  a("completed", m.completed);
  a("limits", m.limits);
  a("residual", m.residual);
  a("refused", m.refused);
}
template <class A>
void describe(A& a, body::Frame& m) {
  a("origin", m.origin);
  a("axes", m.axes);
}
template <class A>
void describe(A& a, body::LocalVector& m) {
  a("segment", m.segment);
  a("vector", m.vector);
}
template <class A>
void describe(A& a, body::AbsoluteVector& m) {
  a("vector", m.vector);
}
template <class A>
void describe(A& a, body::FixedDirection& m) {
  a("vector", m.vector);
}
template <class A>
void describe(A& a, body::BodyDirection& m) {
  a("from", m.from);
  a("to", m.to);
}
template <class A>
void describe(A& a, body::TangentDirection& m) {
  a("x", m.x);
  a("y", m.y);
}
template <class A>
void describe(A& a, body::Reference& m) {
  a("origin", m.origin);
  a("forward", m.forward);
  a("left", m.left);
  a("up", m.up);
}

// --- instructions (§2.2) -------------------------------------------------------------------
template <class A>
void describe(A& a, CoordinateTriple& m) {
  a("horizontal", m.horizontal);
  a("level", m.level);
  a("sagittal", m.sagittal);
}
template <class A>
void describe(A& a, Segment& m) {
  a("proximal", m.proximal);
  a("distal", m.distal);
}
template <class A>
void describe(A& a, Surface& m) {
  a("body_part", m.body_part);
  a("displacement", m.displacement);
  a("point", m.point);
}
template <class A>
void describe(A& a, AngularModifier& m) {
  a("amount", m.amount);
  a("direction", m.direction);
}
template <class A>
void describe(A& a, BendStretchDescription& m) {
  a("kind", m.kind);
  a("degree", m.degree);
}
template <class A>
void describe(A& a, BendStretch& m) {
  a("kind", m.kind);
  a("direction", m.direction);
}
template <class A>
void describe(A& a, ModifiedCoordinateTriple& m) {
  a("head", m.head);
  a("tail", m.tail);
}
template <class A>
void describe(A&, WholeBody&) {}
template <class A>
void describe(A&, WholeRoom&) {}
template <class A>
void describe(A& a, InternalOrigin& m) {
  a("locus", m.locus);
}
template <class A>
void describe(A& a, ExternalOrigin& m) {
  a("locus", m.locus);
}
template <class A>
void describe(A& a, SpaceOrientation& m) {
  a("from", m.from);
  a("to", m.to);
}
template <class A>
void describe(A& a, BodyOrientation& m) {
  a("from", m.from);
  a("to", m.to);
}
template <class A>
void describe(A& a, PerpendicularOrientation& m) {
  a("surface", m.surface);
}
template <class A>
void describe(A& a, LineOfDirection& m) {
  a("tangent", m.tangent);
}
template <class A>
void describe(A& a, AxesOrientation& m) {
  a("right_left", m.right_left);
  a("low_high", m.low_high);
  a("backward_forward", m.backward_forward);
}
template <class A>
void describe(A& a, PlacementModifier& m) {
  a("origin", m.origin);
  a("orientation", m.orientation);
}
template <class A>
void describe(A& a, DeviationDescription& m) {
  a("duration", m.duration);
  a("direction", m.direction);
  a("degree", m.degree);
}
template <class A>
void describe(A& a, Inclusion& m) {
  a("delay", m.delay);
  a("part_list", m.part_list);
  a("degree", m.degree);
}
template <class A>
void describe(A& a, Leading& m) {
  a("parts", m.parts);
}
template <class A>
void describe(A& a, Following& m) {
  a("parts", m.parts);
}
template <class A>
void describe(A& a, Outward& m) {
  a("direction", m.direction);
}
template <class A>
void describe(A& a, Inward& m) {
  a("direction", m.direction);
}
template <class A>
void describe(A& a, Guidance& m) {
  a("surface", m.surface);
}
template <class A>
void describe(A& a, IntermediateJoints& m) {
  a("delay", m.delay);
  a("kind", m.kind);
}
template <class A>
void describe(A& a, DirectionModifiers& m) {
  a("placement", m.placement);
  a("deviations", m.deviations);
  a("inclusions", m.inclusions);
  a("intermediate_joints", m.intermediate_joints);
}
template <class A>
void describe(A& a, DirectionSign& m) {
  a("duration", m.duration);
  a("direction", m.direction);
  a("proximal_joint", m.proximal_joint);
  a("kind", m.kind);
  a("modifiers", m.modifiers);
}
template <class A>
void describe(A& a, RevolutionQuantity& m) {
  a("sign", m.sign);
  a("magnitude", m.magnitude);
  a("origin", m.origin);
}
template <class A>
void describe(A& a, RevolutionSign& m) {
  a("duration", m.duration);
  a("proximal_joint", m.proximal_joint);
  a("axis", m.axis);
  a("amount", m.amount);
  a("kind", m.kind);
  a("modifier", m.modifier);
}
template <class A>
void describe(A& a, FacingSign& m) {
  a("duration", m.duration);
  a("area", m.area);
  a("direction", m.direction);
  a("modifier", m.modifier);
}
template <class A>
void describe(A& a, Vector& m) {
  a("x", m.x);
  a("y", m.y);
  a("z", m.z);
}
template <class A>
void describe(A& a, ShapeDescription& m) {
  a("duration", m.duration);
  a("proximal_joint", m.proximal_joint);
  a("path", m.path);
  a("kind", m.kind);
  a("modifier", m.modifier);
}
template <class A>
void describe(A& a, NullInstruction& m) {
  a("duration", m.duration);
}

// --- contacts and supports (§5.2, §6) -------------------------------------------------------
template <class A>
void describe(A& a, ContactBodySource& m) {
  a("figure", m.figure);
  a("which", m.which);
  a("using_sphere", m.using_sphere);
}
template <class A>
void describe(A& a, ContactObjectSource& m) {
  a("object", m.object);
}
template <class A>
void describe(A& a, VirtualContact& m) {
  a("source", m.source);
  a("location", m.location);
  a("direction", m.direction);
  a("point", m.point);
}
template <class A>
void describe(A& a, GeneratedContact& m) {
  a("action", m.action);
  a("joint", m.joint);
  a("part", m.part);
  a("at", m.at);
}
template <class A>
void describe(A& a, SupportPoint& m) {
  a("joint", m.joint);
  a("point", m.point);
}

// --- the network's messages (§2.3) ----------------------------------------------------------
template <class A>
void describe(A& a, ActivePair& m) {
  a("id", m.id);
  a("processor", m.processor);
  a("fixed_end", m.fixed_end);
  a("augmented_scope_joint", m.augmented_scope_joint);
  a("local_order", m.local_order);
  a("kind", m.kind);
  a("query_cross", m.query_cross);
  a("query_joint", m.query_joint);
}
template <class A>
void describe(A& a, InstructionEvent& m) {
  a("kind", m.kind);
  a("id", m.id);
  a("processor", m.processor);
  a("instruction", m.instruction);
  a("detail", m.detail);
  a("limit", m.limit);
  a("residual", m.residual);
}
template <class A>
void describe(A& a, BeginCycle& m) {
  a("time", m.time);
  a("elapsed", m.elapsed);
}
template <class A>
void describe(A& a, CycleReport& m) {
  a("active", m.active);
  a("shortest_delay", m.shortest_delay);
  a("dormant", m.dormant);
  a("events", m.events);
}
template <class A>
void describe(A& a, StepAnswer& m) {
  a("resolved", m.resolved);
  a("origin", m.origin);
  a("axes", m.axes);
  a("position", m.position);
  a("root", m.root);
}
template <class A>
void describe(A& a, Execute& m) {
  a("ids", m.ids);
  a("interval", m.interval);
  a("answer", m.answer);
}
template <class A>
void describe(A& a, ContactProgress& m) {
  a("block", m.block);
  a("place", m.place);
  a("difference_vector", m.difference_vector);
  a("current_distance", m.current_distance);
  a("influence", m.influence);
  a("displacement", m.displacement);
  a("facing_left", m.facing_left);
  a("facing_limit", m.facing_limit);
}
template <class A>
void describe(A& a, ExecuteDone& m) {
  a("events", m.events);
  a("contacts", m.contacts);
}
template <class A>
void describe(A& a, AttachContact& m) {
  a("block", m.block);
  a("sign", m.sign);
  a("place", m.place);
  a("pair", m.pair);
  a("generated", m.generated);
  a("fixed_end", m.fixed_end);
  a("contact", m.contact);
  a("at", m.at);
  a("until", m.until);
  a("duration_interval", m.duration_interval);
  a("lower_limit", m.lower_limit);
  a("upper_limit", m.upper_limit);
  a("addressing", m.addressing);
  a("initial_distance", m.initial_distance);
  a("other_figure", m.other_figure);
  a("other_slides", m.other_slides);
}
template <class A>
void describe(A& a, ContactAck& m) {
  a("pair", m.pair);
}
template <class A>
void describe(A& a, ContactQuery& m) {
  a("block", m.block);
  a("place", m.place);
  a("from", m.from);
}
template <class A>
void describe(A& a, ContactPoint& m) {
  a("point", m.point);
  a("last", m.last);
  a("direction", m.direction);
  a("addressing", m.addressing);
}
template <class A>
void describe(A& a, AchieveContacts& m) {
  a("interval", m.interval);
  a("blocks", m.blocks);
  a("turn", m.turn);
}
template <class A>
void describe(A& a, Query& m) {
  a("kind", m.kind);
  a("joint", m.joint);
  a("segment", m.segment);
  a("reference", m.reference);
  a("local", m.local);
}
template <class A>
void describe(A& a, QueryReply& m) {
  a("vector", m.vector);
  a("matrix", m.matrix);
  a("frame", m.frame);
  a.segment("segment", m.segment);
  a.snapshot("snapshot", m.snapshot);
  a("root", m.root);
  a("twist", m.twist);
}
template <class A>
void describe(A& a, Mutation& m) {
  a("primitive", m.kind);
  a("joint", m.joint);
  a("other", m.other);
  a("vector", m.vector);
  a("amount", m.amount);
  a("toward", m.toward);
  a("directions", m.directions);
  a("steps", m.steps);
}
template <class A>
void describe(A& a, MutationReply& m) {
  a("result", m.result);
  a("results", m.results);
  a("root", m.root);
}
template <class A>
void describe(A&, Stop&) {}
template <class A>
void describe(A& a, ProgressionStart& m) {
  a("time", m.time);
}
template <class A>
void describe(A& a, Progress& m) {
  a("time", m.time);
  a("interval", m.interval);
}
template <class A>
void describe(A& a, Dispatch& m) {
  a("processor", m.processor);
  a("start", m.start);
  a("instruction", m.instruction);
}
template <class A>
void describe(A& a, DispatchAck& m) {
  a("in_time", m.in_time);
}
template <class A>
void describe(A& a, ProgressReport& m) {
  a("events", m.events);
  a("contacts", m.contacts);
  a("dispatches", m.dispatches);
}
template <class A>
void describe(A& a, Balance& m) {
  a("time", m.time);
  a("supports", m.supports);
}
template <class A>
void describe(A& a, BalanceReport& m) {
  a("adjusted", m.adjusted);
  a("shift", m.shift);
  a("events", m.events);
}

}  // namespace labansim::messages::codec
