#pragma once
/// The headless client's script language (docs/client-scripts.md): a YAML list of timed actions,
/// waits and expectations, parsed and checked in full before anything runs.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace velos::client::script {

enum class ActionKind { OpenDoor, CloseDoor, BlockArea, UnblockArea, GuideGroup, SoundAlarm, Move, GoTo, Halt,
                        Pause, Resume, Step, Speed, Stop, Reset, SeaState, Heading, Hazard, Leave };

/// One `do:` action. What `name` and `numbers` hold depends on `kind`:
/// - OpenDoor, CloseDoor: name = the door; numbers = {}.
/// - BlockArea, UnblockArea: numbers = {x0, y0, x1, y1}, two opposite corners in m, as written.
/// - GuideGroup: name = the group; numbers = {x, y}, the target in m.
/// - Move: numbers = {vx, vy}, the avatar's desired velocity in m/s. Halt: numbers = {0, 0}.
/// - GoTo: numbers = {x, y}, the avatar's target in m.
/// - Step: numbers = {N}, integer = N >= 1 ticks. Reset: numbers = {N}, integer = N, the seed.
/// - Speed: numbers = {S}, S > 0 (times real time). Heading: numbers = {deg}, the wave heading.
/// - SeaState: numbers = {hs, tp}, significant wave height in m and peak period in s, both > 0.
/// - Hazard: name = the zone; numbers = {state (0 passable, 1 slowed, 2 impassable), speed factor
///   (1 unless given), visibility in m (0: clear air, unless given), water depth in m (0: dry)}.
/// - SoundAlarm, Pause, Resume, Stop, Leave: nothing.
/// `deck` is set only when the action says `deck D` (BlockArea, UnblockArea, GuideGroup).
struct Action {
  ActionKind kind{ActionKind::Leave};
  std::string name;
  std::vector<double> numbers;
  std::optional<int> deck;
  std::string text;          ///< the action as written, e.g. "open door D3"
  std::uint64_t integer{0};  ///< Step's N and Reset's seed, exactly (numbers[0] may round a big seed)
};

/// What a condition reads: numeric quantities and true/false flags, by name. The names are those
/// of quantity_names() and flag_names(); a condition asks for no other.
class Quantities {
 public:
  virtual ~Quantities() = default;
  virtual double value(std::string_view name) const = 0;
  virtual bool flag(std::string_view name) const = 0;
};

/// A condition's expression tree. `and` binds tighter than `or`; `not` tighter than both.
struct Condition {
  enum class Kind { Or, And, Not, Flag, Compare };
  enum class Op { Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual };
  Kind kind{Kind::Flag};
  std::vector<std::shared_ptr<const Condition>> operands;  ///< Or, And: two or more; Not: one
  std::string name;                                        ///< Flag, Compare: what is read
  Op op{Op::Equal};                                        ///< Compare
  double number{0.0};                                      ///< Compare: the right-hand side
};

struct Step {
  enum class Kind { Do, At, Wait, WaitUntil, Expect } kind{Kind::Do};
  double seconds{0.0};  ///< At: simulated time, s; Wait: wall-clock time, s (both >= 0)
  Action action;        ///< Do, At
  std::shared_ptr<const Condition> condition;  ///< WaitUntil, Expect
  int line{0};          ///< of the step in the script file, 1-based
};

struct Script {
  std::string file;
  std::vector<Step> steps;
};

/// Reads and checks a script file. Throws scene::InputError (file, line, column, problem,
/// expected) at the first thing wrong: bad YAML, a step that is not a mapping, an unknown or
/// duplicate key, a wrong type, an unknown action or condition name, a bad argument.
Script load_script(const std::filesystem::path& file);
/// The same, from text; `file_name` names the source in errors and in Script::file.
Script parse_script(const std::string& text, const std::string& file_name);

bool evaluate(const Condition& condition, const Quantities& q);
/// The condition and the values it read, e.g. "arrived >= 18 (arrived = 12)".
std::string describe(const Condition& condition, const Quantities& q);
/// The condition alone, e.g. "all arrived or time > 120".
std::string to_string(const Condition& condition);

/// The names a condition may read: numeric quantities, then flags (two-word "all arrived").
const std::vector<std::string_view>& quantity_names();
const std::vector<std::string_view>& flag_names();

}  // namespace velos::client::script
