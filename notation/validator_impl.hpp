#pragma once
// Internal to the validator (validator.cpp: program, figures, streams, progression, contacts;
// validate_instructions.cpp: instructions and their parts).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "body/skeleton.hpp"
#include "notation/validator.hpp"

namespace labansim::notation::detail {

namespace m = labansim::messages;

class Validator {
 public:
  explicit Validator(const ValidateOptions& options)
      : options_(options), diags_(options.max_errors) {}
  Diagnostics take() { return std::move(diags_); }

  void program(const m::Program& p);

  // validate_instructions.cpp
  void instruction(const m::Instruction& i, const std::string& path,
                   std::optional<body::JointName> distal, const body::Rooting* rooting);
  void direction_sign(const m::DirectionSign& d, const std::string& path);
  void direction(const m::DirectionDescription& d, const std::string& path);
  void surface(const m::Surface& s, const std::string& path);
  void placement(const m::PlacementModifier& p, const std::string& path);
  void proximal(body::JointName proximal, const std::string& path,
                std::optional<body::JointName> distal, const body::Rooting* rooting);
  void fraction(const m::Rational& r, const std::string& path, std::string_view message);
  /// §6.1 shapes in the progression stream: a whole-body shape of the position kind names two
  /// places on the floor and no support sign overlaps it; a support joint has no shape.
  void progression_shapes(const m::ProgressionStream& p, const std::string& path);

  void report(const std::string& path, std::string message, std::string expected = {},
              std::string found = {});

 private:
  void figure(const m::FigureProgram& f, const std::string& path);
  /// Checks a concurrency at `path` (its substreams at path/sub{n}); returns its duration.
  std::optional<m::Rational> concurrency(const m::Concurrency& c, const std::string& path,
                                         std::optional<body::JointName> distal,
                                         const body::Rooting* rooting);
  void progression(const m::ProgressionStream& p, const std::string& path,
                   const body::Rooting* rooting);
  // validate_kneel.cpp: a knee as a progression agent (a kneel).
  void kneels(const m::ProgressionStream& p, const std::string& path);
  // validate_progression_agents.cpp: which agents and instructions the progression block takes.
  void progression_agents(const m::ProgressionStream& p, const std::string& path);
  void contacts(const m::ContactProgram& c, const std::string& path);
  void objects(const std::vector<m::ObjectDeclaration>& objects);
  void text_field(std::string_view s, const std::string& path, std::string_view what);

  ValidateOptions options_;
  Diagnostics diags_;
  std::vector<std::string> figure_names_;
  std::vector<std::string> object_names_;
};

/// "'left shoulder'"
std::string quoted_joint(body::JointName j);
std::string path_index(const std::string& path, std::string_view name, std::size_t i);

}  // namespace labansim::notation::detail
