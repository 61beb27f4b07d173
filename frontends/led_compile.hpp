#pragma once
// The LED compiler's inside, shared by led_compile.cpp (the driver, supports, gestures, arms,
// head, chest), led_presigns.cpp (bent and stretched signs, presigns), led_turns.cpp (turns,
// pins, facing) and led_contacts.cpp (contact bows and releases). Not part of the front ends' interface.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "frontends/led_score.hpp"
#include "messages/program.hpp"
#include "support/diagnostic.hpp"

namespace labansim::frontends::led {

using body::JointName;
using messages::Rational;

/// A joint's stream built in time order: gaps become null instructions.
class StreamBuilder {
 public:
  /// False (nothing added) when `start` is before the end of what the stream already holds.
  bool add(const Rational& start, messages::Instruction instruction);
  bool empty() const { return substream_.instructions.empty(); }
  messages::Stream stream() && {
    messages::Stream s;
    s.elements.push_back(std::move(substream_));
    return s;
  }

 private:
  Rational end_{0};
  messages::Substream substream_;
};

/// What governs a direction or turn sign besides its column.
enum class Presign : std::uint8_t { none, head, chest, limb };

/// The facts each symbol carries into compilation, found before it.
struct SymbolNotes {
  bool used = false;         // compiled (alone or as part of another sign), or listed
  bool listed = false;       // listed in a warning as not compiled
  int volume = 0;            // Dirn: the Volm item (1 relaxed .. 4 stretched) below it
  Presign presign = Presign::none;
  int presign_symbol = -1;   // Dirn/Rotn: the presign that governs it
  int pin = -1;              // Rotn: the pin that gives its amount
};

class Compiler {
 public:
  Compiler(const LedScore& score, std::string_view file, const Rational& seconds_per_pixel,
           Diagnostics& warnings);
  messages::Program run();
  /// After run(): for each symbol (file order), whether it was compiled (false: listed in a
  /// warning with the reason). Every symbol is one or the other.
  std::vector<bool> compiled() const;

  // --- shared by the parts ---
  struct Figure {
    messages::FigureProgram program;
    std::map<JointName, StreamBuilder> streams;
    /// End of the last progression instruction of each agent (joint value; 255 whole body).
    std::map<int, Rational> agent_end;
    /// The line of the sign that gave the starting facing (0: none yet).
    int facing_line = 0;
  };
  const LedSymbol& symbol(int k) const { return score_.symbols[static_cast<std::size_t>(k)]; }
  /// The symbol's start and duration in pixels: the starting position (below the double bar)
  /// takes [0, lead) where lead is the double bar's distance from the time origin.
  Rational start_of(const LedSymbol& s) const;
  Rational duration_of(const LedSymbol& s) const;
  bool in_start(const LedSymbol& s) const { return s.y < score_.double_bar_y; }
  /// Lists a symbol that is not compiled, with the reason.
  void skip(int k, const std::string& reason);
  void note(int k, const std::string& what);
  /// Adds a progression instruction for `agent` (a joint, or nullopt: the whole body); false
  /// when it would overlap the agent's previous one.
  bool progress(Figure& f, std::optional<JointName> agent, const Rational& start,
                messages::Instruction instruction);
  std::vector<int> overlapping(LedMenu menu, int x1, int x2, int y1, int y2) const;
  /// The symbols (indices into order_: [first, last)) whose extent along the page may meet
  /// [y1, y2]: those starting by y2 and less than the tallest symbol's height before y1.
  std::pair<std::size_t, std::size_t> window(int y1, int y2) const;

  const LedScore& score_;
  std::string file_;
  Rational seconds_per_pixel_;
  Diagnostics& warnings_;
  std::vector<SymbolNotes> notes_;
  std::vector<int> order_;  // symbol indices by y, then line
  std::vector<int> order_y_;  // their y, for window()
  int tallest_ = 0;           // the largest height of a symbol that is not a staff line
  std::vector<Figure> figures_;

 private:
  // led_presigns.cpp
  void find_volumes();
  void find_presigns();

  void compile_direction(int k);
  void compile_support(Figure& f, int k, const messages::CoordinateTriple& t);
  void compile_limb(Figure& f, int k, const messages::CoordinateTriple& t, JointName joint,
                    JointName proximal, const char* part);
  void compile_remaining(int k);

  // led_turns.cpp
  void find_pins();
  void compile_turn(int k);
  void compile_facing(int k);
  void compile_pin(int k);
  void starting_facing(Figure& f, int k, int eighths);

  // led_contacts.cpp
  void compile_contacts();
};

/// The coordinate triple of a `Dirn` item (1..11) at a level; nullopt for other items.
std::optional<messages::CoordinateTriple> dirn_triple(int item, LedLevel level);
/// How far two intervals overlap (LINTEL's loverlap): positive when they do.
inline int overlap(int a1, int a2, int b1, int b2) {
  return (a2 < b2 ? a2 : b2) - (a1 > b1 ? a1 : b1);
}

}  // namespace labansim::frontends::led
