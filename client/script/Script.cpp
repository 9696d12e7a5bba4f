#include "client/script/Script.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <type_traits>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "common/scene/SceneError.hpp"
#include "common/scene/YamlReader.hpp"

namespace velos::client::script {

namespace {

using scene::InputError;
using ConditionPtr = std::shared_ptr<const Condition>;

// Built with append: GCC 12's -Wrestrict misfires on chains of std::string operator+.
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(parts), ...);
  return s;
}

std::string join(const std::vector<std::string_view>& names, std::string_view separator) {
  std::string s;
  for (const auto name : names) {
    if (!s.empty()) s.append(separator);
    s.append(name);
  }
  return s;
}

/// Shortest text that reads back as `v`: 18 -> "18", 12.5 -> "12.5".
std::string shortest(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

/// A value read from a session, for people: counts as integers, others to 6 digits.
std::string readable(double v) {
  char buf[48];
  if (std::isfinite(v) && v == std::rint(v) && std::abs(v) < 1e15)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// A mistake inside a scalar (an action or a condition): `offset` is the byte in the scalar's text
/// where it is; the YAML layer turns that into a line and column of the file.
struct TextError {
  std::size_t offset;
  std::string problem;
  std::string expected;
};

std::optional<double> finite_number(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> integer(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  long long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string in_quotes(std::string_view s) { return cat("'", s, "'"); }

// ---- conditions --------------------------------------------------------------------------------

bool is_alpha(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool is_alnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

struct Token {
  enum class Kind { Word, Number, Op, Open, Close, End, Bad } kind;
  std::string_view text;
  std::size_t offset;
};

std::vector<Token> lex_condition(std::string_view s) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  const std::size_t n = s.size();
  while (true) {
    while (i < n && is_space(s[i])) ++i;
    if (i == n) break;
    const char c = s[i];
    std::size_t j = i + 1;
    Token::Kind kind = Token::Kind::Bad;
    if (is_alpha(c)) {
      while (j < n && is_alnum(s[j])) ++j;
      kind = Token::Kind::Word;
    } else if (is_digit(c) || c == '.' ||
               ((c == '+' || c == '-') && j < n && (is_digit(s[j]) || s[j] == '.'))) {
      // A number runs on through letters so that "18abc" is one bad number, not 18 and a word.
      while (j < n && (is_alnum(s[j]) || s[j] == '.' ||
                       ((s[j] == '+' || s[j] == '-') && (s[j - 1] == 'e' || s[j - 1] == 'E'))))
        ++j;
      kind = Token::Kind::Number;
    } else if (c == '<' || c == '>') {
      if (j < n && s[j] == '=') ++j;
      kind = Token::Kind::Op;
    } else if ((c == '=' || c == '!') && j < n && s[j] == '=') {
      ++j;
      kind = Token::Kind::Op;
    } else if (c == '(') {
      kind = Token::Kind::Open;
    } else if (c == ')') {
      kind = Token::Kind::Close;
    } else {
      while (j < n && !is_space(s[j]) && s[j] != '(' && s[j] != ')') ++j;
    }
    tokens.push_back({kind, s.substr(i, j - i), i});
    i = j;
  }
  tokens.push_back({Token::Kind::End, {}, n});
  return tokens;
}

std::string condition_grammar() {
  return cat("a flag (", join(flag_names(), ", "), ") or NAME OP NUMBER with NAME one of ",
             join(quantity_names(), ", "), " and OP one of < <= > >= == !=, joined by and, or, not and ( )");
}

class ConditionParser {
 public:
  explicit ConditionParser(std::string_view text) : tokens_(lex_condition(text)) {}

  ConditionPtr parse() {
    ConditionPtr c = parse_or();
    if (peek().kind == Token::Kind::Close)
      fail(peek(), "found ')' without a '(' before it", "'and', 'or' or the end of the condition");
    if (peek().kind != Token::Kind::End) fail(peek(), found(peek()), "'and', 'or' or the end of the condition");
    return c;
  }

 private:
  const Token& peek() const { return tokens_[i_]; }
  const Token& next() { return tokens_[i_ < tokens_.size() - 1 ? i_++ : i_]; }
  bool accept_word(std::string_view w) {
    if (peek().kind != Token::Kind::Word || peek().text != w) return false;
    ++i_;
    return true;
  }

  static std::string found(const Token& t) {
    return t.kind == Token::Kind::End ? std::string("found the end of the condition") : cat("found ", in_quotes(t.text));
  }
  [[noreturn]] static void fail(const Token& t, std::string problem, std::string expected) {
    throw TextError{t.offset, std::move(problem), std::move(expected)};
  }

  ConditionPtr parse_or() { return parse_list(Condition::Kind::Or, "or", &ConditionParser::parse_and); }
  ConditionPtr parse_and() { return parse_list(Condition::Kind::And, "and", &ConditionParser::parse_unary); }

  ConditionPtr parse_list(Condition::Kind kind, std::string_view word, ConditionPtr (ConditionParser::*operand)()) {
    ConditionPtr first = (this->*operand)();
    if (!accept_word(word)) return first;
    auto list = std::make_shared<Condition>();
    list->kind = kind;
    list->operands.push_back(std::move(first));
    do {
      list->operands.push_back((this->*operand)());
    } while (accept_word(word));
    return list;
  }

  ConditionPtr parse_unary() {
    const Token& t = next();
    auto c = std::make_shared<Condition>();
    if (t.kind == Token::Kind::Open) {
      ConditionPtr inner = parse_or();
      if (peek().kind != Token::Kind::Close)
        fail(peek(), found(peek()),
             cat("')' to close the '(' at character ", std::to_string(t.offset + 1), ", or 'and', 'or'"));
      next();
      return inner;
    }
    if (t.kind != Token::Kind::Word) fail(t, found(t), cat("a condition: ", condition_grammar()));
    if (t.text == "not") {
      c->kind = Condition::Kind::Not;
      c->operands.push_back(parse_unary());
      return c;
    }
    if (t.text == "all") {
      const Token& a = next();
      if (a.kind != Token::Kind::Word || a.text != "arrived")
        fail(a, cat(found(a), " after 'all'"), "'arrived' (the flag 'all arrived')");
      c->kind = Condition::Kind::Flag;
      c->name = "all arrived";
      return c;
    }
    const auto& flags = flag_names();
    if (std::find(flags.begin(), flags.end(), t.text) != flags.end()) {
      c->kind = Condition::Kind::Flag;
      c->name = std::string(t.text);
      return c;
    }
    const auto& names = quantity_names();
    if (std::find(names.begin(), names.end(), t.text) == names.end()) {
      if (t.text == "and" || t.text == "or") fail(t, found(t), cat("a condition before and after it: ", condition_grammar()));
      fail(t, cat("unknown name ", in_quotes(t.text), " in the condition"),
           cat("one of the flags ", join(flags, ", "), " or the quantities ", join(names, ", ")));
    }
    c->kind = Condition::Kind::Compare;
    c->name = std::string(t.text);
    const Token& op = next();
    if (op.kind != Token::Kind::Op)
      fail(op, cat(found(op), " after ", in_quotes(t.text)), "a comparison: < <= > >= == or != and a number");
    static constexpr std::pair<std::string_view, Condition::Op> kOps[] = {
        {"<", Condition::Op::Less},    {"<=", Condition::Op::LessEqual}, {">", Condition::Op::Greater},
        {">=", Condition::Op::GreaterEqual}, {"==", Condition::Op::Equal}, {"!=", Condition::Op::NotEqual}};
    for (const auto& [text, o] : kOps)
      if (op.text == text) c->op = o;
    const Token& number = next();
    const auto v = number.kind == Token::Kind::Number ? finite_number(number.text) : std::nullopt;
    if (!v) fail(number, cat(found(number), " after ", in_quotes(cat(t.text, " ", op.text))), "a finite number");
    c->number = *v;
    return c;
  }

  std::vector<Token> tokens_;
  std::size_t i_{0};
};

// ---- actions -----------------------------------------------------------------------------------

constexpr std::string_view kActions =
    "one of: open door NAME, close door NAME, block area X0 Y0 X1 Y1 [deck D], unblock area X0 Y0 X1 Y1 "
    "[deck D], guide group NAME to X Y [deck D], sound alarm, move VX VY, go to X Y, halt, pause, resume, "
    "step N, speed S, stop, reset seed N, sea state hs H tp T, heading DEG, "
    "hazard ZONE passable|slowed|impassable [factor F] [visibility V] [water D], leave";

class ActionParser {
 public:
  explicit ActionParser(std::string_view text) : text_(text) {
    std::size_t i = 0;
    while (true) {
      while (i < text.size() && is_space(text[i])) ++i;
      if (i == text.size()) break;
      std::size_t j = i;
      while (j < text.size() && !is_space(text[j])) ++j;
      words_.push_back({text.substr(i, j - i), i});
      i = j;
    }
  }

  Action parse() {
    Action a;
    a.text = std::string(text_);
    if (words_.empty()) throw TextError{0, "the action is empty", std::string(kActions)};
    const Word verb = words_[0];
    i_ = 1;
    const std::string_view v = verb.text;
    if (v == "open" || v == "close") {
      a.kind = v == "open" ? ActionKind::OpenDoor : ActionKind::CloseDoor;
      keyword("door", cat(v, " door NAME"));
      a.name = std::string(word("a door name", cat(v, " door NAME")));
    } else if (v == "block" || v == "unblock") {
      a.kind = v == "block" ? ActionKind::BlockArea : ActionKind::UnblockArea;
      const std::string form = cat(v, " area X0 Y0 X1 Y1 [deck D]");
      keyword("area", form);
      for (const char* what : {"X0", "Y0", "X1", "Y1"}) a.numbers.push_back(number(cat(what, " in m"), form));
      a.deck = deck(form);
    } else if (v == "guide") {
      const std::string form = "guide group NAME to X Y [deck D]";
      keyword("group", form);
      a.kind = ActionKind::GuideGroup;
      a.name = std::string(word("a group name", form));
      keyword("to", form);
      a.numbers.push_back(number("X in m", form));
      a.numbers.push_back(number("Y in m", form));
      a.deck = deck(form);
    } else if (v == "sound") {
      a.kind = ActionKind::SoundAlarm;
      keyword("alarm", "sound alarm");
    } else if (v == "move") {
      a.kind = ActionKind::Move;
      a.numbers.push_back(number("VX in m/s", "move VX VY"));
      a.numbers.push_back(number("VY in m/s", "move VX VY"));
    } else if (v == "go") {
      a.kind = ActionKind::GoTo;
      keyword("to", "go to X Y");
      a.numbers.push_back(number("X in m", "go to X Y"));
      a.numbers.push_back(number("Y in m", "go to X Y"));
    } else if (v == "halt") {
      a.kind = ActionKind::Halt;
      a.numbers = {0.0, 0.0};
    } else if (v == "pause") {
      a.kind = ActionKind::Pause;
    } else if (v == "resume") {
      a.kind = ActionKind::Resume;
    } else if (v == "step") {
      a.kind = ActionKind::Step;
      a.integer = static_cast<std::uint64_t>(whole("N, a positive number of ticks", "step N", 1));
      a.numbers.push_back(static_cast<double>(a.integer));
    } else if (v == "speed") {
      a.kind = ActionKind::Speed;
      a.numbers.push_back(positive("S, a speed-up > 0", "speed S"));
    } else if (v == "stop") {
      a.kind = ActionKind::Stop;
    } else if (v == "reset") {
      a.kind = ActionKind::Reset;
      keyword("seed", "reset seed N");
      a.integer = static_cast<std::uint64_t>(whole("N, a seed >= 0", "reset seed N", 0));
      a.numbers.push_back(static_cast<double>(a.integer));
    } else if (v == "sea") {
      a.kind = ActionKind::SeaState;
      const std::string form = "sea state hs H tp T";
      keyword("state", form);
      keyword("hs", form);
      a.numbers.push_back(positive("H, the significant wave height in m, > 0", form));
      keyword("tp", form);
      a.numbers.push_back(positive("T, the peak period in s, > 0", form));
    } else if (v == "heading") {
      a.kind = ActionKind::Heading;
      a.numbers.push_back(number("DEG, the wave heading in degrees", "heading DEG"));
    } else if (v == "hazard") {
      const std::string form = "hazard ZONE passable|slowed|impassable [factor F] [visibility V] [water D]";
      a.kind = ActionKind::Hazard;
      a.name = std::string(word("a hazard zone's name", form));
      const std::size_t state_at = i_;
      const std::string_view state = word("passable, slowed or impassable", form);
      double code = 0.0;
      if (state == "passable") code = 0.0;
      else if (state == "slowed") code = 1.0;
      else if (state == "impassable") code = 2.0;
      else {
        i_ = state_at;
        fail_here("passable, slowed or impassable", form);
      }
      double factor = 1.0, visibility = 0.0, water = 0.0;
      bool has_factor = false, has_visibility = false, has_water = false;
      while (i_ < words_.size()) {
        const std::string_view k = words_[i_].text;
        if (k == "factor" && !has_factor) {
          ++i_;
          const std::size_t at = i_;
          factor = positive("F, a speed factor in (0, 1]", form);
          if (factor > 1.0) {
            i_ = at;
            fail_here("F, a speed factor in (0, 1]", form);
          }
          has_factor = true;
        } else if (k == "visibility" && !has_visibility) {
          ++i_;
          visibility = positive("V, the visibility in m, > 0", form);
          has_visibility = true;
        } else if (k == "water" && !has_water) {
          ++i_;
          water = positive("D, the water depth in m, > 0", form);
          has_water = true;
        } else {
          fail_here("factor F, visibility V, water D or the end of the action", form);
        }
      }
      a.numbers = {code, factor, visibility, water};
    } else if (v == "leave") {
      a.kind = ActionKind::Leave;
    } else {
      throw TextError{verb.offset, cat("unknown action ", in_quotes(v)), std::string(kActions)};
    }
    if (i_ < words_.size()) {
      const Word& last = words_[i_ - 1];
      throw TextError{words_[i_].offset,
                      cat("found ", in_quotes(words_[i_].text), " after the action ",
                          in_quotes(text_.substr(0, last.offset + last.text.size()))),
                      "the end of the action"};
    }
    return a;
  }

 private:
  struct Word {
    std::string_view text;
    std::size_t offset;
  };

  [[noreturn]] void fail_here(const std::string& expected, const std::string& form) const {
    if (i_ < words_.size())
      throw TextError{words_[i_].offset, cat("found ", in_quotes(words_[i_].text), " in ", in_quotes(form)), expected};
    throw TextError{text_.size(), cat("found the end of the action in ", in_quotes(form)), expected};
  }
  std::string_view word(const std::string& expected, const std::string& form) {
    if (i_ >= words_.size()) fail_here(expected, form);
    return words_[i_++].text;
  }
  void keyword(std::string_view k, const std::string& form) {
    if (i_ >= words_.size() || words_[i_].text != k) fail_here(in_quotes(k), form);
    ++i_;
  }
  double number(const std::string& what, const std::string& form) {
    const auto v = i_ < words_.size() ? finite_number(words_[i_].text) : std::nullopt;
    if (!v) fail_here(cat(what, ", a finite number"), form);
    ++i_;
    return *v;
  }
  double positive(const std::string& what, const std::string& form) {
    const auto v = i_ < words_.size() ? finite_number(words_[i_].text) : std::nullopt;
    if (!v || *v <= 0.0) fail_here(what, form);
    ++i_;
    return *v;
  }
  long long whole(const std::string& what, const std::string& form, long long lo,
                  long long hi = std::numeric_limits<long long>::max()) {
    const auto v = i_ < words_.size() ? integer(words_[i_].text) : std::nullopt;
    if (!v || *v < lo || *v > hi) fail_here(cat(what, ", an integer"), form);
    ++i_;
    return *v;
  }
  std::optional<int> deck(const std::string& form) {
    if (i_ >= words_.size()) return std::nullopt;
    keyword("deck", form);
    return static_cast<int>(whole("D, a deck id in [0, 65534]", form, 0, 65534));
  }

  std::string_view text_;
  std::vector<Word> words_;
  std::size_t i_{0};
};

// ---- the YAML layer ----------------------------------------------------------------------------

constexpr const char* kStepForms =
    "a mapping: 'do: ACTION', 'at: SECONDS' with 'do: ACTION', 'wait: SECONDS', 'wait until: CONDITION' "
    "or 'expect: CONDITION'";

class ScriptReader {
 public:
  ScriptReader(const std::string& text, std::string file) : source_(text), r_(std::move(file)) {}

  Script read() {
    YAML::Node root;
    try {
      root = YAML::Load(source_);
    } catch (const YAML::ParserException& e) {
      throw InputError(r_.file(), e.mark.line + 1, e.mark.column + 1, cat("not valid YAML: ", e.msg),
                       "a YAML list of steps");
    }
    if (!root || root.IsNull())
      throw InputError(r_.file(), 1, 1, "the script is empty", "a list of steps (see docs/client-scripts.md)");
    if (!root.IsSequence()) r_.fail(root, "the script is not a list", cat("a list of steps, each ", kStepForms));
    Script s;
    s.file = r_.file();
    std::size_t index = 0;
    for (const YAML::Node& n : root) s.steps.push_back(step(n, ++index));
    return s;
  }

 private:
  struct Entry {
    YAML::Node key;
    YAML::Node value;
  };

  Step step(const YAML::Node& n, std::size_t index) const {
    const std::string which = cat("step ", std::to_string(index));
    if (!n.IsMap()) r_.fail(n, cat(which, " is not a mapping"), kStepForms);
    if (n.size() == 0) r_.fail(n, cat(which, " is empty"), kStepForms);
    static constexpr std::string_view kKeys[] = {"at", "do", "wait", "wait until", "expect"};
    std::optional<Entry> entries[std::size(kKeys)];
    const Entry* action = nullptr;  // the one of do, wait, wait until, expect
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) r_.fail(kv.first, cat("a key of ", which, " is not text"), "at, do, wait, wait until or expect");
      const std::string& key = kv.first.Scalar();
      const auto k = std::find(std::begin(kKeys), std::end(kKeys), key) - std::begin(kKeys);
      if (k == std::ssize(kKeys))
        r_.fail(kv.first, cat("unknown key ", in_quotes(key), " in ", which), "one of: at, do, wait, wait until, expect");
      if (entries[k]) r_.fail(kv.first, cat("duplicate key ", in_quotes(key), " in ", which), "each key once per step");
      entries[k].emplace(Entry{kv.first, kv.second});
      if (k == 0) continue;
      if (action)
        r_.fail(kv.first, cat(which, " has both ", in_quotes(action->key.Scalar()), " and ", in_quotes(key)),
                "one of do (with an optional at), wait, wait until or expect per step");
      action = &*entries[k];
    }
    const auto& at = entries[0];
    if (!action) r_.fail(n, cat(which, " has 'at' but no 'do'"), "'at: SECONDS' with 'do: ACTION' in the same step");
    if (at && !entries[1])
      r_.fail(at->key, cat("'at' goes with 'do' only, not with ", in_quotes(action->key.Scalar())),
              "'at: SECONDS' with 'do: ACTION' in the same step");

    Step s;
    s.line = r_.where(n).first;
    const std::string& key = action->key.Scalar();
    if (key == "do") {
      s.kind = at ? Step::Kind::At : Step::Kind::Do;
      if (at) s.seconds = seconds(*at, "a simulated time >= 0 s");
      s.action = parse_in(*action, "an action", [](std::string_view t) { return ActionParser(t).parse(); });
    } else if (key == "wait") {
      s.kind = Step::Kind::Wait;
      s.seconds = seconds(*action, "a wall-clock time >= 0 s");
    } else {
      s.kind = key == "expect" ? Step::Kind::Expect : Step::Kind::WaitUntil;
      s.condition = parse_in(*action, "a condition", [](std::string_view t) { return ConditionParser(t).parse(); });
    }
    return s;
  }

  double seconds(const Entry& e, const std::string& expected) const {
    const std::string& key = e.key.Scalar();
    if (e.value.IsNull()) r_.fail(e.key, cat(in_quotes(key), " has no value"), expected);
    const double v = r_.number(e.value, key);
    if (v < 0.0) r_.fail(e.value, cat(key, " is ", e.value.Scalar(), ", below 0"), expected);
    return v;
  }

  /// Parses the scalar `e.value` with `parse`, turning a TextError into a located InputError.
  template <class Parse>
  std::invoke_result_t<Parse, std::string_view> parse_in(const Entry& e, const std::string& what, Parse parse) const {
    const std::string& key = e.key.Scalar();
    if (e.value.IsNull()) r_.fail(e.key, cat(in_quotes(key), " has no value"), what);
    if (!e.value.IsScalar()) r_.fail(e.value, cat(in_quotes(key), " is not text"), what);
    try {
      return parse(e.value.Scalar());
    } catch (const TextError& err) {
      const auto [line, column] = column_of(e.value, err.offset);
      throw InputError(r_.file(), line, column, err.problem, err.expected);
    }
  }

  /// Where the byte `offset` of scalar `node` is in the file: exact when the scalar is written on
  /// one line as it reads (plain, or quoted without escapes); the scalar's start otherwise.
  std::pair<int, int> column_of(const YAML::Node& node, std::size_t offset) const {
    // Not a structured binding: clang 14 (the fuzz build) cannot capture one in the lambda below.
    const std::pair<int, int> where = r_.where(node);
    const int line = where.first, column = where.second;
    const int pos = node.Mark().pos;
    const std::string& s = node.Scalar();
    if (pos < 0 || line == 0 || static_cast<std::size_t>(pos) >= source_.size()) return {line, column};
    const auto at = static_cast<std::size_t>(pos);
    const auto shift = [&](std::size_t extra) { return column + static_cast<int>(extra + offset); };
    // A plain scalar never starts with a quote, so a quote here opens a quoted one.
    if (source_[at] == '"' || source_[at] == '\'')
      return source_.compare(at + 1, s.size(), s) == 0 ? std::pair{line, shift(1)} : std::pair{line, column};
    if (source_.compare(at, s.size(), s) == 0) return {line, shift(0)};
    return {line, column};
  }

  const std::string& source_;
  scene::YamlReader r_;
};

void render(const Condition& c, std::string& out) {
  const auto operand = [&](const Condition& o, bool parens) {
    if (parens) out.append("(");
    render(o, out);
    if (parens) out.append(")");
  };
  switch (c.kind) {
    case Condition::Kind::Or:
    case Condition::Kind::And:
      for (std::size_t i = 0; i < c.operands.size(); ++i) {
        if (i > 0) out.append(c.kind == Condition::Kind::Or ? " or " : " and ");
        operand(*c.operands[i], c.kind == Condition::Kind::And && c.operands[i]->kind == Condition::Kind::Or);
      }
      return;
    case Condition::Kind::Not: {
      const Condition& o = *c.operands.front();
      out.append("not ");
      operand(o, o.kind == Condition::Kind::Or || o.kind == Condition::Kind::And);
      return;
    }
    case Condition::Kind::Flag: out.append(c.name); return;
    case Condition::Kind::Compare: {
      static constexpr const char* kOps[] = {"<", "<=", ">", ">=", "==", "!="};
      out.append(c.name).append(" ").append(kOps[static_cast<int>(c.op)]).append(" ").append(shortest(c.number));
      return;
    }
  }
}

void collect(const Condition& c, std::vector<const Condition*>& leaves) {
  if (c.kind == Condition::Kind::Flag || c.kind == Condition::Kind::Compare) {
    const bool seen = std::any_of(leaves.begin(), leaves.end(), [&](const Condition* l) { return l->name == c.name; });
    if (!seen) leaves.push_back(&c);
    return;
  }
  for (const auto& o : c.operands) collect(*o, leaves);
}

}  // namespace

const std::vector<std::string_view>& quantity_names() {
  static const std::vector<std::string_view> names = {"time",    "tick",        "agents", "arrived",
                                                      "moving",  "interrupted", "waiting", "mii",
                                                      "events",  "rejected",    "participants", "frames"};
  return names;
}

const std::vector<std::string_view>& flag_names() {
  static const std::vector<std::string_view> names = {"all arrived", "finished", "paused", "running"};
  return names;
}

bool evaluate(const Condition& c, const Quantities& q) {
  switch (c.kind) {
    case Condition::Kind::Or:
      return std::any_of(c.operands.begin(), c.operands.end(), [&](const auto& o) { return evaluate(*o, q); });
    case Condition::Kind::And:
      return std::all_of(c.operands.begin(), c.operands.end(), [&](const auto& o) { return evaluate(*o, q); });
    case Condition::Kind::Not: return !evaluate(*c.operands.front(), q);
    case Condition::Kind::Flag: return q.flag(c.name);
    case Condition::Kind::Compare: {
      const double v = q.value(c.name);
      switch (c.op) {
        case Condition::Op::Less: return v < c.number;
        case Condition::Op::LessEqual: return v <= c.number;
        case Condition::Op::Greater: return v > c.number;
        case Condition::Op::GreaterEqual: return v >= c.number;
        case Condition::Op::Equal: return v == c.number;
        case Condition::Op::NotEqual: return v != c.number;
      }
    }
  }
  return false;
}

std::string to_string(const Condition& c) {
  std::string out;
  render(c, out);
  return out;
}

std::string describe(const Condition& c, const Quantities& q) {
  std::string out = to_string(c);
  std::vector<const Condition*> leaves;
  collect(c, leaves);
  out.append(" (");
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    const Condition& l = *leaves[i];
    if (i > 0) out.append(", ");
    out.append(l.name).append(" = ");
    out.append(l.kind == Condition::Kind::Flag ? (q.flag(l.name) ? "true" : "false") : readable(q.value(l.name)));
  }
  out.append(")");
  return out;
}

Script parse_script(const std::string& text, const std::string& file_name) {
  return ScriptReader(text, file_name).read();
}

Script load_script(const std::filesystem::path& file) {
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file)) throw InputError(name, 0, 0, "no such file", "a script file (YAML)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, 0, 0, "cannot be read", "a readable script file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_script(text.str(), name);
}

}  // namespace velos::client::script
