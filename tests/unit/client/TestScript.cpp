#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>
#include <thread>

#include "client/script/Script.hpp"
#include "client/script/ScriptRunner.hpp"
#include "common/scene/SceneError.hpp"
#include "tests/support/TempFiles.hpp"

using namespace velos::client::script;
using velos::scene::InputError;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

namespace {

/// Fixed values and flags, by name; a name not set reads 0 / false.
class Values : public Quantities {
 public:
  std::map<std::string, double, std::less<>> values;
  std::map<std::string, bool, std::less<>> flags;
  double value(std::string_view name) const override {
    const auto it = values.find(name);
    return it == values.end() ? 0.0 : it->second;
  }
  bool flag(std::string_view name) const override {
    const auto it = flags.find(name);
    return it != flags.end() && it->second;
  }
};

/// A scripted session: each advance() moves the simulated time on by `step` s and then runs
/// `on_advance`; once `end_after` calls have succeeded, advance() says the session is gone.
class FakeSession : public Session {
 public:
  Values state;
  double step{1.0};
  int end_after{-1};
  int advances{0};  // calls that returned true
  int calls{0};     // all calls
  std::vector<milliseconds> budgets;
  std::vector<std::pair<double, Action>> performed;  // (time, action)
  std::function<void(FakeSession&)> on_advance;
  std::function<void(const Action&)> on_perform;
  std::function<void(FakeSession&)> on_end;  // the news taken by the first call that says gone

  double time() const { return state.value("time"); }
  double value(std::string_view name) const override { return state.value(name); }
  bool flag(std::string_view name) const override { return state.flag(name); }
  void perform(const Action& a) override {
    if (on_perform) on_perform(a);
    performed.emplace_back(time(), a);
  }
  bool advance(milliseconds budget) override {
    ++calls;
    budgets.push_back(budget);
    if (end_after >= 0 && advances >= end_after) {
      if (on_end && calls == advances + 1) on_end(*this);
      return false;
    }
    ++advances;
    state.values["time"] = time() + step;
    if (on_advance) on_advance(*this);
    // Wall time passes too, a little, so that deadlines are reached without a hot loop.
    std::this_thread::sleep_for(std::min(budget, milliseconds(1)));
    return true;
  }
};

Script parse(const std::string& text) { return parse_script(text, "s.yaml"); }

/// The one condition of a one-step `expect` script.
std::shared_ptr<const Condition> condition(const std::string& text) {
  const Script s = parse("- expect: " + text + "\n");
  EXPECT_EQ(s.steps.size(), 1u);
  return s.steps.at(0).condition;
}

Action action(const std::string& text) {
  const Script s = parse("- do: " + text + "\n");
  EXPECT_EQ(s.steps.size(), 1u);
  return s.steps.at(0).action;
}

/// The InputError that parsing `text` throws (a test failure if it throws none).
InputError error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("", 0, 0, "", "");
}

auto far_deadline() { return Clock::now() + std::chrono::seconds(30); }

}  // namespace

// ---- parsing -----------------------------------------------------------------------------------

TEST(ScriptParse, EveryStepKind) {
  const Script s = parse(
      "# comments allowed\n"
      "- at: 12.5            # simulated time\n"
      "  do: open door D3\n"
      "- do: sound alarm      # immediately\n"
      "- wait: 1.5\n"
      "- wait until: all arrived or time > 120\n"
      "- expect: arrived >= 18\n"
      "- expect: mii > 0 and not paused\n");
  EXPECT_EQ(s.file, "s.yaml");
  ASSERT_EQ(s.steps.size(), 6u);

  EXPECT_EQ(s.steps[0].kind, Step::Kind::At);
  EXPECT_DOUBLE_EQ(s.steps[0].seconds, 12.5);
  EXPECT_EQ(s.steps[0].action.kind, ActionKind::OpenDoor);
  EXPECT_EQ(s.steps[0].action.name, "D3");
  EXPECT_EQ(s.steps[0].action.text, "open door D3");
  EXPECT_EQ(s.steps[0].line, 2);

  EXPECT_EQ(s.steps[1].kind, Step::Kind::Do);
  EXPECT_EQ(s.steps[1].action.kind, ActionKind::SoundAlarm);
  EXPECT_EQ(s.steps[1].line, 4);

  EXPECT_EQ(s.steps[2].kind, Step::Kind::Wait);
  EXPECT_DOUBLE_EQ(s.steps[2].seconds, 1.5);
  EXPECT_EQ(s.steps[2].line, 5);

  EXPECT_EQ(s.steps[3].kind, Step::Kind::WaitUntil);
  ASSERT_TRUE(s.steps[3].condition);
  EXPECT_EQ(to_string(*s.steps[3].condition), "all arrived or time > 120");
  EXPECT_EQ(s.steps[3].line, 6);

  EXPECT_EQ(s.steps[4].kind, Step::Kind::Expect);
  EXPECT_EQ(to_string(*s.steps[4].condition), "arrived >= 18");
  EXPECT_EQ(s.steps[4].line, 7);

  EXPECT_EQ(s.steps[5].kind, Step::Kind::Expect);
  EXPECT_EQ(to_string(*s.steps[5].condition), "mii > 0 and not paused");
  EXPECT_EQ(s.steps[5].line, 8);
}

TEST(ScriptParse, FlowStepsQuotedTextAndAnEmptyList) {
  const Script s = parse("- {at: 0, do: 'halt'}\n- {wait: 0}\n- {expect: \"finished\"}\n");
  ASSERT_EQ(s.steps.size(), 3u);
  EXPECT_EQ(s.steps[0].kind, Step::Kind::At);
  EXPECT_DOUBLE_EQ(s.steps[0].seconds, 0.0);
  EXPECT_EQ(s.steps[0].action.kind, ActionKind::Halt);
  EXPECT_DOUBLE_EQ(s.steps[1].seconds, 0.0);
  EXPECT_EQ(s.steps[2].condition->kind, Condition::Kind::Flag);
  EXPECT_TRUE(parse("[]\n").steps.empty());
}

TEST(ScriptParse, EveryActionKind) {
  struct Case {
    std::string text;
    ActionKind kind;
    std::string name;
    std::vector<double> numbers;
    std::optional<int> deck;
  };
  const std::vector<Case> cases = {
      {"open door D3", ActionKind::OpenDoor, "D3", {}, {}},
      {"close door fire-door-2", ActionKind::CloseDoor, "fire-door-2", {}, {}},
      {"block area -1 2.5 3 4", ActionKind::BlockArea, "", {-1, 2.5, 3, 4}, {}},
      {"block area 0 0 1 1 deck 5", ActionKind::BlockArea, "", {0, 0, 1, 1}, 5},
      {"unblock area 1e1 +2 3 4 deck 0", ActionKind::UnblockArea, "", {10, 2, 3, 4}, 0},
      {"guide group group-A to 10 -4", ActionKind::GuideGroup, "group-A", {10, -4}, {}},
      {"guide group crew to 1 2 deck 4", ActionKind::GuideGroup, "crew", {1, 2}, 4},
      {"sound alarm", ActionKind::SoundAlarm, "", {}, {}},
      {"move 1.2 -0.5", ActionKind::Move, "", {1.2, -0.5}, {}},
      {"go to 3 4", ActionKind::GoTo, "", {3, 4}, {}},
      {"halt", ActionKind::Halt, "", {0, 0}, {}},
      {"pause", ActionKind::Pause, "", {}, {}},
      {"resume", ActionKind::Resume, "", {}, {}},
      {"step 10", ActionKind::Step, "", {10}, {}},
      {"speed 0.5", ActionKind::Speed, "", {0.5}, {}},
      {"stop", ActionKind::Stop, "", {}, {}},
      {"reset seed 0", ActionKind::Reset, "", {0}, {}},
      {"sea state hs 2.5 tp 9", ActionKind::SeaState, "", {2.5, 9}, {}},
      {"heading -30", ActionKind::Heading, "", {-30}, {}},
      {"hazard fwd-corridor impassable", ActionKind::Hazard, "fwd-corridor", {2, 1, 0, 0}, {}},
      {"hazard corridor slowed visibility 2 factor 0.5", ActionKind::Hazard, "corridor", {1, 0.5, 2, 0}, {}},
      {"hazard corridor slowed water 0.3", ActionKind::Hazard, "corridor", {1, 1, 0, 0.3}, {}},
      {"hazard corridor passable", ActionKind::Hazard, "corridor", {0, 1, 0, 0}, {}},
      {"leave", ActionKind::Leave, "", {}, {}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const Action a = action(c.text);
    EXPECT_EQ(a.kind, c.kind);
    EXPECT_EQ(a.name, c.name);
    EXPECT_EQ(a.numbers, c.numbers);
    EXPECT_EQ(a.deck, c.deck);
    EXPECT_EQ(a.text, c.text);
  }
  EXPECT_EQ(action("step 10").integer, 10u);
  EXPECT_EQ(action("reset seed 9223372036854775807").integer, 9223372036854775807ull);
  EXPECT_EQ(action("  go   to  3   4 ").numbers, (std::vector<double>{3, 4}));
}

TEST(ScriptCondition, AndBindsTighterThanOr) {
  const auto c = condition("finished or paused and running");
  ASSERT_EQ(c->kind, Condition::Kind::Or);
  ASSERT_EQ(c->operands.size(), 2u);
  EXPECT_EQ(c->operands[0]->kind, Condition::Kind::Flag);
  EXPECT_EQ(c->operands[0]->name, "finished");
  ASSERT_EQ(c->operands[1]->kind, Condition::Kind::And);
  EXPECT_EQ(c->operands[1]->operands[0]->name, "paused");
  EXPECT_EQ(c->operands[1]->operands[1]->name, "running");

  // finished, not paused, not running: a or (b and c) holds; (a or b) and c would not.
  Values v;
  v.flags["finished"] = true;
  EXPECT_TRUE(evaluate(*c, v));
  const auto grouped = condition("(finished or paused) and running");
  EXPECT_FALSE(evaluate(*grouped, v));
  EXPECT_EQ(to_string(*grouped), "(finished or paused) and running");
  EXPECT_EQ(to_string(*c), "finished or paused and running");

  const auto three = condition("finished or paused or running and all arrived and time > 1");
  ASSERT_EQ(three->kind, Condition::Kind::Or);
  EXPECT_EQ(three->operands.size(), 3u);
  EXPECT_EQ(three->operands[2]->operands.size(), 3u);
}

TEST(ScriptCondition, NotAndParentheses) {
  Values v;
  v.flags["paused"] = true;
  EXPECT_FALSE(evaluate(*condition("not paused"), v));
  EXPECT_TRUE(evaluate(*condition("not not paused"), v));
  EXPECT_FALSE(evaluate(*condition("not (paused or running)"), v));
  EXPECT_TRUE(evaluate(*condition("not (paused and running)"), v));
  // not binds tighter than and: (not running) and paused.
  const auto c = condition("not running and paused");
  ASSERT_EQ(c->kind, Condition::Kind::And);
  EXPECT_EQ(c->operands[0]->kind, Condition::Kind::Not);
  EXPECT_TRUE(evaluate(*c, v));
  EXPECT_EQ(to_string(*condition("not (paused or running)")), "not (paused or running)");
  EXPECT_EQ(to_string(*condition("((arrived>=18))")), "arrived >= 18");
  EXPECT_TRUE(evaluate(*condition("((paused))"), v));
}

TEST(ScriptCondition, ComparisonsAndNames) {
  Values v;
  v.values["arrived"] = 12;
  v.values["time"] = -0.5;
  EXPECT_TRUE(evaluate(*condition("arrived < 13"), v));
  EXPECT_FALSE(evaluate(*condition("arrived < 12"), v));
  EXPECT_TRUE(evaluate(*condition("arrived <= 12"), v));
  EXPECT_FALSE(evaluate(*condition("arrived > 12"), v));
  EXPECT_TRUE(evaluate(*condition("arrived >= 12"), v));
  EXPECT_FALSE(evaluate(*condition("arrived >= 12.5"), v));
  EXPECT_TRUE(evaluate(*condition("arrived == 12"), v));
  EXPECT_FALSE(evaluate(*condition("arrived != 12"), v));
  EXPECT_TRUE(evaluate(*condition("arrived>=1e1"), v));
  EXPECT_TRUE(evaluate(*condition("time>-1"), v));
  EXPECT_FALSE(evaluate(*condition("time < -1"), v));
  for (const auto name : quantity_names()) {
    SCOPED_TRACE(name);
    const auto c = condition(std::string(name) + " == 0");
    EXPECT_EQ(c->kind, Condition::Kind::Compare);
    EXPECT_EQ(c->name, name);
  }
  for (const auto name : flag_names()) {
    SCOPED_TRACE(name);
    EXPECT_EQ(condition(std::string(name))->name, name);
  }
  v.flags["all arrived"] = true;
  EXPECT_TRUE(evaluate(*condition("all   arrived"), v));
}

TEST(ScriptCondition, DescribeShowsTheValuesUsed) {
  Values v;
  v.values["arrived"] = 12;
  v.values["time"] = 121.25;
  v.values["mii"] = 3;
  EXPECT_EQ(describe(*condition("arrived >= 18"), v), "arrived >= 18 (arrived = 12)");
  EXPECT_EQ(describe(*condition("all arrived or time > 120"), v),
            "all arrived or time > 120 (all arrived = false, time = 121.25)");
  EXPECT_EQ(describe(*condition("mii > 0 and not paused or mii > 5"), v),
            "mii > 0 and not paused or mii > 5 (mii = 3, paused = false)");
}

// ---- errors: each at the exact line and column -------------------------------------------------

struct ErrorCase {
  std::string text;
  int line;
  int column;
  std::string mentions;
};

void expect_errors(const std::vector<ErrorCase>& cases) {
  for (const ErrorCase& c : cases) {
    SCOPED_TRACE(c.text);
    const InputError e = error_of(c.text);
    EXPECT_EQ(e.file(), "s.yaml");
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.mentions), std::string::npos) << e.what();
  }
}

TEST(ScriptErrors, TheFileAndItsSteps) {
  expect_errors({
      {"- do: halt\n- do: [pause\n", 3, 1, "not valid YAML"},
      {"", 1, 1, "the script is empty"},
      {"# only a comment\n", 1, 1, "the script is empty"},
      {"do: halt\n", 1, 1, "the script is not a list"},
      {"- do: halt\n- open door D3\n", 2, 3, "step 2 is not a mapping"},
      {"- do: halt\n- [do, halt]\n", 2, 3, "step 2 is not a mapping"},
      {"- do: halt\n- {}\n", 2, 3, "step 2 is empty"},
      {"- do: halt\n-   wiat: 1\n", 2, 5, "unknown key 'wiat' in step 2; expected one of: at, do, wait"},
      {"- do: halt\n  do: pause\n", 2, 3, "duplicate key 'do'"},
      {"- do: halt\n  wait: 1\n", 2, 3, "has both 'do' and 'wait'"},
      {"- expect: paused\n  wait until: running\n", 2, 3, "has both 'expect' and 'wait until'"},
      {"- do: halt\n- at: 3\n", 2, 3, "has 'at' but no 'do'"},
      {"- wait: 3\n  at: 3\n", 2, 3, "'at' goes with 'do' only"},
      {"- at: soon\n  do: halt\n", 1, 7, "at is 'soon'"},
      {"- at: -1\n  do: halt\n", 1, 7, "below 0"},
      {"- at:\n  do: halt\n", 1, 3, "'at' has no value"},
      {"- wait: [1]\n", 1, 9, "wait is not a number"},
      {"- wait: -0.5\n", 1, 9, "below 0"},
      {"- wait: .inf\n", 1, 9, "a finite number"},
      {"- do:\n", 1, 3, "'do' has no value"},
      {"- do: [open, door]\n", 1, 7, "'do' is not text"},
      {"- expect: {a: 1}\n", 1, 11, "'expect' is not text"},
  });
}

TEST(ScriptErrors, Actions) {
  expect_errors({
      {"- do: halt\n- do: fly away\n", 2, 7, "unknown action 'fly'; expected one of: open door NAME"},
      {"- do: \"\"\n", 1, 8, "the action is empty"},
      {"- do: open door\n", 1, 16, "found the end of the action in 'open door NAME'; expected a door name"},
      {"- do: open window W1\n", 1, 12, "found 'window'"},
      {"- do: \"open window W1\"\n", 1, 13, "found 'window'"},
      {"- do: close door D1 D2\n", 1, 21, "found 'D2' after the action 'close door D1'"},
      {"- do: block area 1 2 x 4\n", 1, 22, "found 'x' in 'block area X0 Y0 X1 Y1 [deck D]'; expected X1"},
      {"- do: unblock area 1 2 3\n", 1, 25, "expected Y1"},
      {"- do: block area 0 0 1 1 deck\n", 1, 30, "expected D, a deck id"},
      {"- do: block area 0 0 1 1 deck 70000\n", 1, 31, "found '70000'"},
      {"- do: block area 0 0 1 1 level 2\n", 1, 26, "expected 'deck'"},
      {"- do: guide group A 1 2\n", 1, 21, "expected 'to'"},
      {"- do: guide group A to 1\n", 1, 25, "expected Y in m"},
      {"- do: sound the alarm\n", 1, 13, "expected 'alarm'"},
      {"- do: move 1 nan\n", 1, 14, "expected VY in m/s, a finite number"},
      {"- do: move 1 1e999\n", 1, 14, "a finite number"},
      {"- do: go 3 4\n", 1, 10, "expected 'to'"},
      {"- do: halt now\n", 1, 12, "found 'now' after the action 'halt'; expected the end of the action"},
      {"- do: pause 2\n", 1, 13, "the end of the action"},
      {"- do: hazard fwd burning\n", 1, 18, "found 'burning' in 'hazard ZONE passable|slowed|impassable [factor F] [visibility V] [water D]'; expected passable"},
      {"- do: hazard fwd slowed factor 1.5\n", 1, 32, "a speed factor in (0, 1]"},
      {"- do: hazard fwd slowed visibility 0\n", 1, 36, "the visibility in m, > 0"},
      {"- do: hazard fwd slowed smoke 2\n", 1, 25, "expected factor F, visibility V, water D or the end of the action"},
      {"- do: hazard\n", 1, 13, "a hazard zone's name"},
      {"- do: step 0\n", 1, 12, "positive number of ticks"},
      {"- do: step 1.5\n", 1, 12, "an integer"},
      {"- do: step\n", 1, 11, "found the end of the action"},
      {"- do: speed -1\n", 1, 13, "found '-1'"},
      {"- do: speed 0\n", 1, 13, "> 0"},
      {"- do: reset 5\n", 1, 13, "expected 'seed'"},
      {"- do: reset seed -1\n", 1, 18, "a seed >= 0"},
      {"- do: sea state hs 0 tp 5\n", 1, 20, "significant wave height"},
      {"- do: sea state hs 2 tp inf\n", 1, 25, "peak period"},
      {"- do: sea state 2 9\n", 1, 17, "expected 'hs'"},
      {"- do: heading inf\n", 1, 15, "the wave heading in degrees, a finite number"},
      {"- do: leave now\n", 1, 13, "the end of the action"},
      {"- at: 1\n  do: resume please\n", 2, 14, "found 'please'"},
  });
}

TEST(ScriptErrors, Conditions) {
  expect_errors({
      {"- expect: finished\n- expect: arived >= 18\n", 2, 11, "unknown name 'arived' in the condition"},
      {"- expect: arrived\n", 1, 18, "found the end of the condition after 'arrived'; expected a comparison"},
      {"- expect: arrived = 18\n", 1, 19, "found '='"},
      {"- expect: arrived >= many\n", 1, 22, "found 'many' after 'arrived >='; expected a finite number"},
      {"- expect: arrived >= 18abc\n", 1, 22, "found '18abc'"},
      {"- expect: arrived >=\n", 1, 21, "expected a finite number"},
      {"- expect: time > inf\n", 1, 18, "expected a finite number"},
      {"- wait until: (finished or paused\n", 1, 34, "expected ')' to close the '(' at character 1"},
      {"- expect: finished)\n", 1, 19, "found ')' without a '('"},
      {"- expect: finished paused\n", 1, 20, "found 'paused'; expected 'and', 'or' or the end"},
      {"- expect: finished or\n", 1, 22, "found the end of the condition; expected a condition"},
      {"- expect: and paused\n", 1, 11, "found 'and'"},
      {"- expect: not\n", 1, 14, "found the end of the condition"},
      {"- expect: all gone\n", 1, 15, "found 'gone' after 'all'; expected 'arrived'"},
      {"- expect: paused and $x\n", 1, 22, "found '$x'"},
      {"- expect: ()\n", 1, 12, "found ')'"},
      {"- expect: \"\"\n", 1, 12, "found the end of the condition"},
      {"- at: 1\n  do: halt\n- wait until: time > 1 or\n    arrived\n", 3, 15, "after 'arrived'"},
  });
  // An unknown name lists the known ones.
  const InputError e = error_of("- expect: arived >= 18\n");
  for (const auto name : quantity_names()) EXPECT_TRUE(velos::test::mentions(e, std::string(name))) << name;
  for (const auto name : flag_names()) EXPECT_TRUE(velos::test::mentions(e, std::string(name))) << name;
}

TEST(ScriptLoad, FromAFileAndAMissingFile) {
  const auto path = velos::test::temp_file("script", "ok", "- do: pause\n- wait: 1\n", ".yaml");
  const Script s = load_script(path);
  EXPECT_EQ(s.file, path.string());
  ASSERT_EQ(s.steps.size(), 2u);
  EXPECT_EQ(s.steps[0].action.kind, ActionKind::Pause);

  const auto bad = velos::test::temp_file("script", "bad", "- do: pause\n- do: jump\n", ".yaml");
  try {
    load_script(bad);
    FAIL() << "no error";
  } catch (const InputError& err) {
    EXPECT_EQ(err.file(), bad.string());
    EXPECT_EQ(err.line(), 2);
    EXPECT_EQ(err.column(), 7);
  }
  EXPECT_THROW(load_script(path.string() + ".missing"), InputError);
}

// ---- the runner --------------------------------------------------------------------------------

TEST(ScriptRun, ActionsHappenAtTheirTimesInOrder) {
  const Script s = parse(
      "- at: 3\n  do: pause\n"
      "- do: sound alarm\n"
      "- at: 5.5\n  do: resume\n"
      "- at: 1\n  do: open door D1\n");  // already past: at once
  FakeSession session;
  std::vector<std::string> log;
  const RunResult r = run_script(s, session, far_deadline(), [&](const std::string& l) { log.push_back(l); });
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(session.performed.size(), 4u);
  EXPECT_EQ(session.performed[0].second.kind, ActionKind::Pause);
  EXPECT_DOUBLE_EQ(session.performed[0].first, 3.0);  // the first advance() reaching 3 s
  EXPECT_EQ(session.performed[1].second.kind, ActionKind::SoundAlarm);
  EXPECT_DOUBLE_EQ(session.performed[1].first, 3.0);  // immediately, without waiting
  EXPECT_EQ(session.performed[2].second.kind, ActionKind::Resume);
  EXPECT_DOUBLE_EQ(session.performed[2].first, 6.0);  // 6 is the first time >= 5.5
  EXPECT_EQ(session.performed[3].second.kind, ActionKind::OpenDoor);
  EXPECT_LE(session.performed[3].first, 7.0);
  ASSERT_EQ(log.size(), 4u);
  EXPECT_EQ(log[0], "t=3.00 s: pause");
  EXPECT_EQ(log[1], "t=3.00 s: sound alarm");
  EXPECT_EQ(log[2], "t=6.00 s: resume");
  EXPECT_EQ(log[3].substr(log[3].find(':')), ": open door D1");
  for (const auto b : session.budgets) EXPECT_LE(b, milliseconds(50));
}

TEST(ScriptRun, ExpectFailureStopsTheScriptWithTheValues) {
  const Script s = parse(
      "- do: pause\n"
      "- expect: arrived >= 10\n"
      "- expect: arrived >= 18 and not paused\n"
      "- do: resume\n");
  FakeSession session;
  session.state.values["arrived"] = 12;
  session.state.flags["paused"] = true;
  const RunResult r = run_script(s, session, far_deadline());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "s.yaml:3: expect failed: arrived >= 18 and not paused (arrived = 12, paused = true)");
  ASSERT_EQ(session.performed.size(), 1u);  // resume never sent
  EXPECT_EQ(session.performed[0].second.kind, ActionKind::Pause);
}

TEST(ScriptRun, ExpectTakesPendingNewsFirst) {
  const Script s = parse("- expect: arrived >= 18\n");
  FakeSession session;
  session.on_advance = [](FakeSession& f) { f.state.values["arrived"] = 18; };
  const RunResult r = run_script(s, session, far_deadline());
  EXPECT_TRUE(r.ok) << r.message;
  ASSERT_EQ(session.budgets.size(), 1u);
  EXPECT_EQ(session.budgets[0], milliseconds(0));
}

TEST(ScriptRun, WaitUntilHoldsOnceTheSessionGetsThere) {
  const Script s = parse("- wait until: arrived >= 5 or paused\n- do: halt\n");
  FakeSession session;
  session.on_advance = [](FakeSession& f) { f.state.values["arrived"] += 1; };
  const RunResult r = run_script(s, session, far_deadline());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(session.advances, 5);
  ASSERT_EQ(session.performed.size(), 1u);
  EXPECT_DOUBLE_EQ(session.performed[0].first, 5.0);
}

TEST(ScriptRun, WaitUntilTimesOutAtTheDeadline) {
  const Script s = parse("- do: sound alarm\n- wait until: all arrived or time < 0\n- do: leave\n");
  FakeSession session;
  const auto start = Clock::now();
  const RunResult r = run_script(s, session, start + milliseconds(150));
  const auto took = Clock::now() - start;
  EXPECT_FALSE(r.ok);
  const std::string prefix = "s.yaml:2: wait until timed out: all arrived or time < 0 (all arrived = false, time = ";
  EXPECT_EQ(r.message.substr(0, prefix.size()), prefix) << r.message;
  EXPECT_GE(took, milliseconds(150));
  EXPECT_LT(took, milliseconds(2000));
  EXPECT_EQ(session.performed.size(), 1u);  // leave never sent
  for (const auto b : session.budgets) EXPECT_LE(b, milliseconds(50));
}

TEST(ScriptRun, AtTimesOutAtTheDeadline) {
  const Script s = parse("- at: 1000\n  do: stop\n");
  FakeSession session;
  session.step = 0.0;  // a session whose time stands still
  const RunResult r = run_script(s, session, Clock::now() + milliseconds(100));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "s.yaml:1: at 1000 s timed out: time = 0 s");
  EXPECT_TRUE(session.performed.empty());
}

TEST(ScriptRun, ASessionThatEndsMayStillSatisfyAWait) {
  const Script s = parse("- wait until: finished\n- expect: arrived == 4\n- do: leave\n");
  // Ends unmet: three calls with news, one that says gone, then no more calls.
  FakeSession unmet;
  unmet.end_after = 3;
  unmet.on_advance = [](FakeSession& f) { f.state.values["arrived"] += 1; };
  const RunResult r1 = run_script(s, unmet, far_deadline());
  EXPECT_FALSE(r1.ok);
  EXPECT_EQ(r1.message, "s.yaml:1: wait until failed, the session ended: finished (finished = false)");
  EXPECT_EQ(unmet.calls, 4);
  EXPECT_TRUE(unmet.performed.empty());

  // The call that says gone also took the last news, "finished": the runner must look again.
  FakeSession met;
  met.end_after = 3;
  met.on_advance = [](FakeSession& f) { f.state.values["arrived"] += 1; };
  met.on_end = [](FakeSession& f) {
    f.state.values["arrived"] += 1;
    f.state.flags["finished"] = true;
  };
  const RunResult r2 = run_script(s, met, far_deadline());
  EXPECT_TRUE(r2.ok) << r2.message;
  EXPECT_EQ(met.calls, 4);
  ASSERT_EQ(met.performed.size(), 1u);  // actions after the end are still sent
  EXPECT_EQ(met.performed[0].second.kind, ActionKind::Leave);
}

TEST(ScriptRun, ASessionEndingBeforeAnAtFailsIt) {
  const Script s = parse("- do: resume\n- at: 100\n  do: stop\n- do: leave\n");
  FakeSession session;
  session.end_after = 4;
  const RunResult r = run_script(s, session, far_deadline());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "s.yaml:2: at 100 s failed, the session ended: time = 4 s");
  ASSERT_EQ(session.performed.size(), 1u);
  EXPECT_EQ(session.calls, 5);
}

TEST(ScriptRun, AfterTheSessionEndsExpectsReadTheLastValues) {
  const Script s = parse("- wait until: finished\n- expect: finished and arrived == 2\n- wait: 0.02\n");
  FakeSession session;
  session.end_after = 2;
  session.on_advance = [](FakeSession& f) {
    f.state.values["arrived"] += 1;
    f.state.flags["finished"] = f.advances == 2;
  };
  const RunResult r = run_script(s, session, far_deadline());
  EXPECT_TRUE(r.ok) << r.message;
  // The wait found finished on the second call; the expect's advance(0) was told the session is
  // gone, and nothing called advance() after that.
  EXPECT_EQ(session.calls, 3);
}

TEST(ScriptRun, WallWaitPassesWallTimeWhileTakingNews) {
  const Script s = parse("- wait: 0.12\n- do: halt\n");
  FakeSession session;
  const auto start = Clock::now();
  const RunResult r = run_script(s, session, far_deadline());
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_GE(Clock::now() - start, milliseconds(120));
  EXPECT_GE(session.calls, 2);
  for (const auto b : session.budgets) EXPECT_LE(b, milliseconds(50));
  EXPECT_EQ(session.performed.size(), 1u);

  FakeSession late;
  const RunResult timed_out = run_script(parse("- do: halt\n- wait: 5\n"), late, Clock::now() + milliseconds(50));
  EXPECT_FALSE(timed_out.ok);
  EXPECT_EQ(timed_out.message, "s.yaml:2: wait 5 s timed out: the deadline passed");
}

TEST(ScriptRun, ASessionErrorFailsTheStep) {
  const Script s = parse("- do: pause\n- do: open door D9\n- do: leave\n");
  FakeSession session;
  session.on_perform = [](const Action& a) {
    if (a.kind == ActionKind::OpenDoor) throw std::runtime_error("no door " + a.name);
  };
  const RunResult r = run_script(s, session, far_deadline());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "s.yaml:2: do failed: no door D9");
  EXPECT_EQ(session.performed.size(), 1u);
}

TEST(ScriptRun, AnEmptyScriptSucceeds) {
  FakeSession session;
  const RunResult r = run_script(parse("[]\n"), session, far_deadline());
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(session.calls, 0);
}
