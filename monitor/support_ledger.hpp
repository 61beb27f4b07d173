#pragma once
// STAND-IN (issue #5, progression branch): what the monitor knows of the figure's supports
// until the contact processing of §5.2 (ContactProcessor and its contact blocks) replaces it.
// The contact instructions the progression processor generates in advance (§6.1) are kept
// until their time and then assimilated into the current set of support contacts; the support
// points of a contact are the floor points of the joint's distal segments' surface spheres
// that touch the floor. Everything the rest of the monitor needs goes through `supports()`
// (and the two views derived from it), so that the lead can swap the ledger for
// ContactProcessor::supports() in one place.
#include <map>
#include <string>
#include <vector>

#include "body/data_base.hpp"
#include "messages/support.hpp"

namespace labansim::monitor {

class SupportLedger {
 public:
  /// Keeps generated contacts until their time.
  void assimilate(const std::vector<messages::GeneratedContact>& contacts);
  /// Makes and releases every contact due by `time` (in time order); returns those applied.
  std::vector<messages::GeneratedContact> update(const messages::Rational& time);

  /// §6.2 "the number and geometry of current support points": THE seam.
  std::vector<messages::SupportPoint> supports(const body::BodyDataBase& db) const;
  /// §5.1 heuristic 1: the joints that carry weight (those with support points).
  std::vector<body::JointName> supporting_joints(const body::BodyDataBase& db) const;
  /// For the frames and the report: "<joint>:<heel|sole|toe>" per supporting joint.
  std::vector<std::string> names(const body::BodyDataBase& db) const;

 private:
  std::vector<messages::GeneratedContact> pending_;
  std::map<body::JointName, messages::SupportPart> in_contact_;
};

}  // namespace labansim::monitor
