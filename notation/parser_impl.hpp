#pragma once
// Internal to the parser (parser.cpp: program, figures, streams; parse_instructions.cpp:
// instructions and their parts). Not installed, not included elsewhere.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "messages/program.hpp"
#include "notation/lexer.hpp"
#include "notation/parser.hpp"

namespace labansim::notation::detail {

namespace m = labansim::messages;

/// Thrown after a diagnostic is recorded; caught at the nearest block, which resynchronises.
struct ParseError {};
/// Thrown when the diagnostics are full: parsing stops.
struct TooManyErrors {};

class Parser {
 public:
  Parser(std::string_view text, std::string_view file, const ParseOptions& options);
  Result<m::Program> run();

  // --- token access (parser.cpp)
  const Token& peek(std::size_t ahead = 0) const;
  bool peek_word(std::string_view w, std::size_t ahead = 0) const;
  bool accept(std::string_view w);
  const Token& next();
  const Token& expect_word(std::string_view w, std::string_view message);
  void expect(TokenKind kind, std::string_view message, std::string_view expected);
  [[noreturn]] void fail(const Token& at, std::string message, std::string expected);
  void error(const Token& at, std::string message, std::string expected);
  void error_at(std::size_t offset, std::string message, std::string expected, std::string found);
  /// Skips to the next token that can start an item of the current block (or its `}`).
  void synchronize();

  // --- source map paths (parser.cpp)
  class Scope {
   public:
    Scope(Parser& p, std::string_view name, std::size_t index, bool indexed);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    Parser& p_;
    std::size_t size_;
  };
  Scope enter(std::string_view name) { return Scope(*this, name, 0, false); }
  Scope enter(std::string_view name, std::size_t index) { return Scope(*this, name, index, true); }
  /// Records the current path at `offset` (first record wins).
  void mark(std::size_t offset);
  /// Records current path + "/" + field at `offset`.
  void mark(std::string_view field, std::size_t offset);

  // --- numbers and words (parse_instructions.cpp)
  m::Rational rational(std::string_view what);
  double real(std::string_view what);
  template <class E, std::size_t N>
  E one_of(const std::array<std::string_view, N>& table, std::string_view message,
           std::string_view expected);
  template <class E, std::size_t N>
  std::optional<E> accept_one_of(const std::array<std::string_view, N>& table);
  body::JointName joint(std::string_view what);
  bool at_joint() const;
  std::string name(std::string_view what);

  // --- instructions and their parts (parse_instructions.cpp)
  bool at_instruction() const;
  m::Instruction instruction();
  m::DirectionSign direction_sign();
  m::RevolutionSign revolution_sign();
  m::FacingSign facing_sign();
  m::ShapeDescription shape_description();
  m::CoordinateTriple triple();
  bool at_triple() const;
  m::DirectionDescription direction_description();
  m::Surface surface();
  m::PlacementModifier placement();
  m::OrientationDesc orientation_desc();
  m::Segment from_to_segment(std::string_view what);
  m::IntermediateJoints intermediate_joints();
  /// Parses `(` item {`,` item} `)` or `()`.
  template <class F>
  void list(std::string_view what, F&& item);

  // --- blocks (parser.cpp)
  void top_level(m::Program& program);
  m::FigureProgram figure(std::size_t index);
  void figure_item(m::FigureProgram& f, std::array<bool, 5>& seen);
  m::Stream stream_body();
  m::Substream substream_block();
  m::Concurrency concurrency_body();
  m::ProgressionStream progression_block();
  m::ProgressionInstruction progression_instruction();
  m::ContactProgram contacts_block();
  m::ContactSign contact_sign();
  m::Contact contact();
  m::ObjectDeclaration object_declaration(std::size_t index);
  m::Vector vector3(std::string_view what);
  /// Parses `{` items `}`, calling item() while not at `}`; recovers after errors.
  template <class F>
  void block(std::string_view what, F&& item);

 private:
  std::string_view text_;
  std::string_view file_;
  ParseOptions options_;
  Diagnostics diags_;
  Diagnostics lex_diags_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::string path_;
};

template <class E, std::size_t N>
std::optional<E> Parser::accept_one_of(const std::array<std::string_view, N>& table) {
  const Token& t = peek();
  if (t.kind != TokenKind::word) return std::nullopt;
  for (std::size_t i = 0; i < N; ++i) {
    if (t.text == table[i]) {
      next();
      return static_cast<E>(i);
    }
  }
  return std::nullopt;
}

template <class E, std::size_t N>
E Parser::one_of(const std::array<std::string_view, N>& table, std::string_view message,
                 std::string_view expected) {
  if (auto e = accept_one_of<E>(table)) return *e;
  fail(peek(), std::string(message), std::string(expected));
}

template <class F>
void Parser::list(std::string_view what, F&& item) {
  expect(TokenKind::lparen, "expected '(' to open " + std::string(what), "'('");
  if (peek().kind == TokenKind::rparen) {
    next();
    return;
  }
  while (true) {
    item();
    if (peek().kind != TokenKind::comma) break;
    next();
  }
  expect(TokenKind::rparen, "expected ',' or ')' in " + std::string(what), "',' or ')'");
}

template <class F>
void Parser::block(std::string_view what, F&& item) {
  expect(TokenKind::lbrace, "expected '{' to open " + std::string(what), "'{'");
  while (peek().kind != TokenKind::rbrace) {
    if (peek().kind == TokenKind::end_of_file) {
      fail(peek(), std::string(what) + " is not closed", "'}'");
    }
    const std::size_t start = pos_;
    try {
      item();
    } catch (const ParseError&) {
      synchronize();
      if (pos_ == start && peek().kind != TokenKind::rbrace) next();
    }
  }
  next();
}

}  // namespace labansim::notation::detail
