#include "network/figure_body.hpp"

#include <filesystem>

#include "body/body_file.hpp"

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
  return db;
}

}  // namespace labansim::network
