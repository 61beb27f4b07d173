// The score language parser, part 1: tokens, recovery, source paths, and the block structure
// (score settings, figures, streams, concurrencies, the progression stream, contacts).
#include "notation/parser.hpp"

#include <algorithm>
#include <string>

#include "notation/parser_impl.hpp"
#include "notation/words.hpp"

namespace labansim::notation {
namespace detail {
namespace {

/// Words that start an item of some block: recovery stops at them.
constexpr std::array<std::string_view, 21> kSyncWords = {
    "seconds", "frame",       "convention", "figure",    "height",     "mass",   "root",
    "stream",  "progression", "contacts",   "direction", "revolution", "facing", "shape",
    "null",    "concurrency", "substream",  "agent",     "contact",    "person", "object"};

bool is_sync_word(const Token& t) {
  if (t.kind != TokenKind::word) return false;
  for (auto w : kSyncWords) {
    if (t.text == w) return true;
  }
  return false;
}

}  // namespace

Parser::Parser(std::string_view text, std::string_view file, const ParseOptions& options)
    : text_(text),
      file_(file),
      options_(options),
      diags_(options.max_errors),
      lex_diags_(options.max_errors) {}

Result<m::Program> Parser::run() {
  tokens_ = lex(text_, file_, lex_diags_, options_.comment_count);
  m::Program program;
  try {
    top_level(program);
  } catch (const TooManyErrors&) {
  }
  if (diags_.empty() && lex_diags_.empty()) return program;
  // Lexical and syntax errors, in the order of the text.
  std::vector<Diagnostic> all = lex_diags_.items();
  all.insert(all.end(), diags_.items().begin(), diags_.items().end());
  std::stable_sort(all.begin(), all.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return a.position.line != b.position.line ? a.position.line < b.position.line
                                              : a.position.column < b.position.column;
  });
  Diagnostics out(options_.max_errors);
  for (auto& d : all) out.add(std::move(d));
  // A source that dropped some was full, so `out` is full too: these only count.
  for (std::size_t i = 0; i < lex_diags_.dropped() + diags_.dropped(); ++i) out.add({});
  return failure(std::move(out));
}

const Token& Parser::peek(std::size_t ahead) const {
  const std::size_t i = pos_ + ahead;
  return i < tokens_.size() ? tokens_[i] : tokens_.back();
}

bool Parser::peek_word(std::string_view w, std::size_t ahead) const {
  const Token& t = peek(ahead);
  return t.kind == TokenKind::word && t.text == w;
}

bool Parser::accept(std::string_view w) {
  if (!peek_word(w)) return false;
  next();
  return true;
}

const Token& Parser::next() {
  const Token& t = peek();
  if (pos_ + 1 < tokens_.size()) ++pos_;
  return t;
}

const Token& Parser::expect_word(std::string_view w, std::string_view message) {
  if (!peek_word(w)) fail(peek(), std::string(message), "'" + std::string(w) + "'");
  return next();
}

void Parser::expect(TokenKind kind, std::string_view message, std::string_view expected) {
  if (peek().kind != kind) fail(peek(), std::string(message), std::string(expected));
  next();
}

void Parser::error_at(std::size_t offset, std::string message, std::string expected,
                      std::string found) {
  if (diags_.full()) {
    diags_.add({});
    throw TooManyErrors{};
  }
  diags_.add({std::string(file_),
              position_of_offset(text_, offset),
              std::move(message),
              std::move(expected),
              std::move(found),
              {}});
}

void Parser::error(const Token& at, std::string message, std::string expected) {
  if (at.kind == TokenKind::invalid) return;  // the lexer has said what is wrong here
  error_at(at.offset, std::move(message), std::move(expected), describe(at));
}

void Parser::fail(const Token& at, std::string message, std::string expected) {
  if (at.kind == TokenKind::end_of_file) {
    // One report for an unfinished file, not one per open block.
    error(at, std::move(message), std::move(expected));
    throw TooManyErrors{};
  }
  error(at, std::move(message), std::move(expected));
  throw ParseError{};
}

void Parser::synchronize() {
  int depth = 0;
  while (peek().kind != TokenKind::end_of_file) {
    const Token& t = peek();
    if (t.kind == TokenKind::lbrace || t.kind == TokenKind::lparen) {
      ++depth;
    } else if (t.kind == TokenKind::rbrace || t.kind == TokenKind::rparen) {
      if (depth == 0) {
        if (t.kind == TokenKind::rbrace) return;
      } else {
        --depth;
      }
    } else if (depth == 0 && is_sync_word(t) &&
               !(t.text == "direction" && pos_ > 0 && tokens_[pos_ - 1].text == "of")) {
      return;
    }
    next();
  }
}

Parser::Scope::Scope(Parser& p, std::string_view name, std::size_t index, bool indexed)
    : p_(p), size_(p.path_.size()) {
  if (!p_.options_.source_map) return;
  p_.path_ += '/';
  p_.path_ += name;
  if (indexed) p_.path_ += std::to_string(index);
}

Parser::Scope::~Scope() {
  if (p_.options_.source_map) p_.path_.resize(size_);
}

void Parser::mark(std::size_t offset) {
  if (options_.source_map) options_.source_map->record(path_, offset);
}

void Parser::mark(std::string_view field, std::size_t offset) {
  if (options_.source_map) options_.source_map->record(path_, field, offset);
}

void Parser::top_level(m::Program& program) {
  bool seen_seconds = false;
  bool seen_rate = false;
  bool seen_convention = false;
  auto once = [&](bool& seen, const Token& t, std::string_view what) {
    if (seen) error(t, std::string(what) + " is set twice", "one setting");
    seen = true;
  };
  while (peek().kind != TokenKind::end_of_file) {
    const std::size_t start = pos_;
    try {
      const Token& t = peek();
      if (accept("seconds")) {
        expect_word("per", "expected 'seconds per time unit'");
        expect_word("time", "expected 'seconds per time unit'");
        expect_word("unit", "expected 'seconds per time unit'");
        once(seen_seconds, t, "seconds per time unit");
        mark("seconds_per_time_unit", peek().offset);
        program.settings.seconds_per_time_unit = rational("seconds per time unit");
      } else if (accept("frame")) {
        expect_word("rate", "expected 'frame rate'");
        once(seen_rate, t, "the frame rate");
        mark("frame_rate", peek().offset);
        program.settings.frame_rate = rational("the frame rate");
      } else if (accept("convention")) {
        once(seen_convention, t, "the coordinate convention");
        program.settings.convention = one_of<m::CoordinateConvention>(
            words::kConvention, "unknown coordinate convention", "'cube' or 'sphere'");
      } else if (peek_word("figure")) {
        program.figures.push_back(figure(program.figures.size()));
      } else if (peek_word("object")) {
        program.objects.push_back(object_declaration(program.objects.size()));
      } else {
        fail(t, "expected a score setting, an object or a figure",
             "'seconds per time unit', 'frame rate', 'convention', 'object' or 'figure'");
      }
    } catch (const ParseError&) {
      synchronize();
      if (pos_ == start) next();
    }
  }
}

m::FigureProgram Parser::figure(std::size_t index) {
  auto scope = enter("figure", index);
  mark(peek().offset);
  next();  // 'figure'
  m::FigureProgram f;
  mark("name", peek().offset);
  f.name = name("a figure name");
  std::array<bool, 5> seen{};
  block("the figure", [&] { figure_item(f, seen); });
  return f;
}

void Parser::figure_item(m::FigureProgram& f, std::array<bool, 5>& seen) {
  const Token& t = peek();
  auto once = [&](std::size_t i, std::string_view what) {
    if (seen[i]) error(t, std::string(what) + " is set twice", "one setting");
    seen[i] = true;
  };
  if (accept("height")) {
    once(0, "the height");
    mark("height", peek().offset);
    f.height = rational("the height");
  } else if (accept("mass")) {
    once(1, "the mass");
    mark("mass", peek().offset);
    f.mass = rational("the mass");
  } else if (accept("body")) {
    once(2, "the body file");
    if (peek().kind != TokenKind::string) {
      fail(peek(), "expected the body file as a string", "a string such as \"body.json\"");
    }
    f.body_file = unquote(next().text);
  } else if (accept("root")) {
    once(3, "the root");
    mark("root", peek().offset);
    f.root = joint("the root joint");
  } else if (accept("facing")) {
    once(4, "the starting facing");
    mark("facing", peek().offset);
    m::StartingFacing sf;
    sf.sense = one_of<m::RevolutionSense>(words::kSense, "expected the sense of the starting facing",
                                          "'clockwise' or 'counterclockwise'");
    sf.magnitude = rational("the starting facing's part of a turn");
    f.facing = sf;
  } else if (accept("stream")) {
    auto scope = enter("stream", f.streams.size());
    mark(t.offset);
    mark("joint", peek().offset);
    m::JointStream js;
    js.joint = joint("the joint of the stream");
    f.streams.push_back(std::move(js));
    f.streams.back().stream = stream_body();
  } else if (peek_word("progression")) {
    if (!f.progression.instructions.empty()) {
      error(t, "a figure has one progression block", "one progression block");
    }
    auto more = progression_block();
    for (auto& pi : more.instructions) f.progression.instructions.push_back(std::move(pi));
  } else if (peek_word("contacts")) {
    if (!f.contacts.signs.empty()) {
      error(t, "a figure has one contacts block", "one contacts block");
    }
    auto more = contacts_block();
    for (auto& cs : more.signs) f.contacts.signs.push_back(std::move(cs));
  } else {
    fail(t, "expected a figure setting, a stream, a progression or contacts block",
         "'height', 'mass', 'body', 'root', 'facing', 'stream', 'progression', 'contacts' or '}'");
  }
}

m::Stream Parser::stream_body() {
  m::Stream s;
  bool bare_open = false;
  block("the stream", [&] {
    const std::size_t k = bare_open ? s.elements.size() - 1 : s.elements.size();
    auto scope = enter("e", k);
    if (at_instruction()) {
      if (!bare_open) {
        mark(peek().offset);
        s.elements.emplace_back(m::Substream{});
        bare_open = true;
      }
      auto& sub = std::get<m::Substream>(s.elements.back());
      auto inner = enter("i", sub.instructions.size());
      sub.instructions.push_back(instruction());
    } else if (peek_word("substream")) {
      bare_open = false;
      mark(peek().offset);
      s.elements.emplace_back(substream_block());
    } else if (accept("concurrency")) {
      bare_open = false;
      mark(tokens_[pos_ - 1].offset);
      s.elements.emplace_back(concurrency_body());
    } else {
      fail(peek(), "expected an instruction, a substream or a concurrency",
           "'direction', 'revolution', 'facing', 'shape', 'null', 'substream', 'concurrency' or "
           "'}'");
    }
  });
  return s;
}

m::Substream Parser::substream_block() {
  next();  // 'substream'
  m::Substream sub;
  block("the substream", [&] {
    if (!at_instruction()) {
      fail(peek(), "expected an instruction in a substream",
           "'direction', 'revolution', 'facing', 'shape', 'null' or '}'");
    }
    auto scope = enter("i", sub.instructions.size());
    sub.instructions.push_back(instruction());
  });
  return sub;
}

m::Concurrency Parser::concurrency_body() {
  m::Concurrency c;
  enum class Mode { none, substreams, bare } mode = Mode::none;
  block("the concurrency", [&] {
    if (peek_word("substream")) {
      if (mode == Mode::bare) {
        error(peek(), "a concurrency holds substreams or instructions, not both", "an instruction");
      }
      mode = Mode::substreams;
      auto scope = enter("sub", c.substreams.size());
      mark(peek().offset);
      c.substreams.push_back(substream_block());
    } else if (at_instruction()) {
      if (mode == Mode::substreams) {
        error(peek(), "a concurrency holds substreams or instructions, not both", "'substream'");
      }
      if (mode != Mode::bare) {
        c.substreams.emplace_back();
        mode = Mode::bare;
      }
      auto scope = enter("sub", c.substreams.size() - 1);
      mark(peek().offset);
      auto& sub = c.substreams.back();
      auto inner = enter("i", sub.instructions.size());
      sub.instructions.push_back(instruction());
    } else {
      fail(peek(), "expected a substream or an instruction in a concurrency",
           "'substream', an instruction or '}'");
    }
  });
  return c;
}

}  // namespace detail

Result<messages::Program> parse(std::string_view text, std::string_view file,
                                const ParseOptions& options) {
  return detail::Parser(text, file, options).run();
}

}  // namespace labansim::notation
