#include "network/figure_body.hpp"

#include <filesystem>
#include <numbers>

#include "body/body_file.hpp"
#include "body/primitives.hpp"

namespace labansim::network {

Result<body::BodyDataBase> make_body(const messages::FigureProgram& figure,
                                     const std::string& score_dir) {
  body::BodyOverrides o;
  if (figure.body_file) {
    std::filesystem::path p(*figure.body_file);
    if (p.is_relative() && !score_dir.empty()) p = std::filesystem::path(score_dir) / p;
    auto r = body::read_body_file(p.string());
    if (!r) return failure(r.error());
    o = r.value();
  }
  if (figure.height) o.height = messages::to_double(*figure.height);
  if (figure.mass) o.mass = messages::to_double(*figure.mass);
  auto db = body::BodyDataBase::standard(o);
  if (figure.root) db.reroot(*figure.root);
  if (figure.facing && figure.facing->magnitude != messages::Rational(0)) {
    // The starting facing (docs/language.md): the whole body and its stance turned about the
    // vertical through the centre of gravity before the first cycle, as ROTATE of the centre
    // of gravity does (a rigid turn: no limit can stop it).
    const double turns = messages::to_double(figure.facing->magnitude);
    const double sense = figure.facing->sense == messages::RevolutionSense::clockwise ? -1 : 1;
    body::rotate(db, body::JointName::center_of_gravity, body::Vec3(0, 0, 1),
                 sense * turns * 2 * std::numbers::pi, body::JointName::center_of_gravity);
  }
  return db;
}

}  // namespace labansim::network
