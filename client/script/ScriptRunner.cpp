#include "client/script/ScriptRunner.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <optional>
#include <thread>

namespace velos::client::script {

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr milliseconds kPoll{50};

std::string seconds_text(double s, const char* format) {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, s);
  return buf;
}

class Runner {
 public:
  Runner(const Script& script, Session& session, Clock::time_point deadline,
         const std::function<void(const std::string&)>& log)
      : script_(script), session_(session), deadline_(deadline), log_(log) {}

  /// Runs one step; the failure message, if it failed.
  std::optional<std::string> run(const Step& step) {
    switch (step.kind) {
      case Step::Kind::Do: perform(step.action); return std::nullopt;
      case Step::Kind::At: {
        const auto reached = [&] { return session_.value("time") >= step.seconds; };
        const auto values = [&] {
          return std::string("time = ").append(seconds_text(session_.value("time"), "%g")).append(" s");
        };
        const std::string what = std::string("at ").append(seconds_text(step.seconds, "%g")).append(" s");
        if (auto failure = wait_for(reached)) return failed(step, std::string(what).append(*failure).append(values()));
        perform(step.action);
        return std::nullopt;
      }
      case Step::Kind::WaitUntil: {
        const Condition& c = *step.condition;
        if (auto failure = wait_for([&] { return evaluate(c, session_); }))
          return failed(step, std::string("wait until").append(*failure).append(describe(c, session_)));
        return std::nullopt;
      }
      case Step::Kind::Expect: {
        take_news(milliseconds(0));
        if (!evaluate(*step.condition, session_))
          return failed(step, std::string("expect failed: ").append(describe(*step.condition, session_)));
        return std::nullopt;
      }
      case Step::Kind::Wait: return wall_wait(step);
    }
    return std::nullopt;
  }

  std::string failed(const Step& step, const std::string& why) const {
    return std::string(script_.file).append(":").append(std::to_string(step.line)).append(": ").append(why);
  }

 private:
  void perform(const Action& a) {
    session_.perform(a);
    if (log_) log_(std::string("t=").append(seconds_text(session_.value("time"), "%.2f")).append(" s: ").append(a.text));
  }

  /// Takes news unless the session is already gone.
  void take_news(milliseconds budget) {
    if (!gone_ && !session_.advance(budget)) gone_ = true;
  }

  /// The budget for the next advance(): the poll interval, or less when the deadline is nearer.
  milliseconds budget(Clock::time_point until) const {
    const auto left = std::chrono::ceil<milliseconds>(until - Clock::now());
    return std::clamp(left, milliseconds(0), kPoll);
  }

  /// Waits until `holds()`; on failure the reason, shaped to follow the step's name.
  template <class Holds>
  std::optional<std::string> wait_for(const Holds& holds) {
    take_news(milliseconds(0));
    while (!holds()) {
      if (gone_) return std::string(" failed, the session ended: ");
      if (Clock::now() >= deadline_) return std::string(" timed out: ");
      take_news(budget(deadline_));
    }
    return std::nullopt;
  }

  std::optional<std::string> wall_wait(const Step& step) {
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(step.seconds));
    while (true) {
      const auto now = Clock::now();
      if (now >= end) return std::nullopt;
      if (now >= deadline_)
        return failed(step, std::string("wait ").append(seconds_text(step.seconds, "%g")).append(" s timed out: the deadline passed"));
      const auto until = std::min(end, deadline_);
      if (gone_)
        std::this_thread::sleep_until(std::min(until, now + kPoll));
      else
        take_news(budget(until));
    }
  }

  const Script& script_;
  Session& session_;
  Clock::time_point deadline_;
  const std::function<void(const std::string&)>& log_;
  bool gone_{false};
};

const char* step_name(Step::Kind k) {
  switch (k) {
    case Step::Kind::Do:
    case Step::Kind::At: return "do";
    case Step::Kind::Wait: return "wait";
    case Step::Kind::WaitUntil: return "wait until";
    case Step::Kind::Expect: return "expect";
  }
  return "step";
}

}  // namespace

RunResult run_script(const Script& script, Session& session, Clock::time_point deadline,
                     const std::function<void(const std::string&)>& log) {
  Runner runner(script, session, deadline, log);
  for (const Step& step : script.steps) {
    std::optional<std::string> failure;
    try {
      failure = runner.run(step);
    } catch (const std::exception& e) {
      failure = runner.failed(step, std::string(step_name(step.kind)).append(" failed: ").append(e.what()));
    }
    if (failure) return {false, *failure};
  }
  return {true, std::string(script.file).append(": ").append(std::to_string(script.steps.size())).append(" steps done")};
}

}  // namespace velos::client::script
