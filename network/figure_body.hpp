#pragma once
// A figure's body data base (§3) as its program describes it: the standard position of the
// standard body, or of the body file's dimensions, scaled to the program's height and mass,
// rooted at its root.
#include <string>

#include "body/data_base.hpp"
#include "messages/program.hpp"
#include "support/result.hpp"

namespace labansim::network {

/// The body of `figure`; its body file (relative to `score_dir` when relative) is read here,
/// and its errors are the result's.
Result<body::BodyDataBase> make_body(const messages::FigureProgram& figure,
                                     const std::string& score_dir);

}  // namespace labansim::network
