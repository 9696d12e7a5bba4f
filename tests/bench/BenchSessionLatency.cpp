// velos-session-bench: the session's frames between processes over shared memory, as a client
// sees them. Three runs, one after the other, each a publisher process (a real crowd stepped at a
// fixed rate, published by SessionPublisher) and subscriber processes (SessionView), all started
// by this program from its own executable (hidden --publisher and --subscriber modes):
//   1. latency:  10,000 agents at 30 Hz, one subscriber: receipt of the whole frame minus its
//                stamp_ns (CLOCK_MONOTONIC, the same clock in every process).
//   2. slow:     the same with a second subscriber that sleeps between polls: the server's
//                step+publish time per tick beside that of run 1.
//   3. recorder: 100,000 agents (50 chunks) at 10 Hz to a reliable recorder: ticks whole.
// With --extras, diagnostics of recorders: run 1 to a reliable recorder (recorder-fast), one that
// polls slowly (slow-recorder), and one that takes nothing until the end (stalled).
// Prints human-readable lines and, last, one JSON line with every figure. Run by hand for the
// figures in docs/session-performance.md; CTest runs --quick only to check that it works.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "client/session/SessionView.hpp"
#include "common/app/CliMain.hpp"
#include "idl/transport/Participant.hpp"
#include "idl/transport/Topics.hpp"
#include "server/dds/SessionPublisher.hpp"
#include "server/dds/WireConvert.hpp"
#include "tests/bench/BenchCrowd.hpp"
#include "tests/support/DomainIds.hpp"
#include "tests/support/Process.hpp"

using namespace velos;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

using bench::CrowdOnDeck;

// ---------------------------------------------------------------------------------------------
// Figures.

/// Nearest-rank percentiles of samples in ms.
json percentiles(std::vector<double> v) {
  json j{{"n", v.size()}};
  if (v.empty()) return j;
  std::sort(v.begin(), v.end());
  auto rank = [&](double p) {
    const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
    return v[std::clamp<std::size_t>(k, 1, v.size()) - 1];
  };
  double sum = 0;
  for (double x : v) sum += x;
  j["p50"] = rank(0.50);
  j["p99"] = rank(0.99);
  j["max"] = v.back();
  j["mean"] = sum / static_cast<double>(v.size());
  return j;
}

double ms_between(std::uint64_t from_ns, std::uint64_t to_ns) {
  return static_cast<double>(static_cast<std::int64_t>(to_ns - from_ns)) / 1e6;
}

/// Every process of a run on one transport (--transport; ROS_DISCOVERY_SERVER, if set, still
/// applies: see ParticipantOptions).
transport::Transport g_transport = transport::Transport::SharedMemory;
std::string g_transport_name = "shm";

transport::ParticipantOptions participant_options(std::uint32_t domain, const char* name) {
  transport::ParticipantOptions p;
  p.domain = domain;
  p.transport = g_transport;
  p.name = name;
  return p;
}

/// The 1-minute load average: the machine is shared, and its load moves the figures.
double load_average() {
  double load = std::nan("");
  std::ifstream("/proc/loadavg") >> load;
  return load;
}

double num(const json& j, const char* key) { return j.contains(key) ? j[key].get<double>() : std::nan(""); }

// ---------------------------------------------------------------------------------------------
// Hidden mode --subscriber: one SessionView; prints one JSON line.

struct SubscriberOptions {
  std::uint32_t domain{test::domain::kSessionBench};
  bool reliable{false};
  int poll_sleep_ms{0};   // 0: block on the frame reader; else sleep this long between polls
  double timeout{120.0};  // s, the whole life of the process
  std::string ready_file;
  std::string stall_file;  // if set: take nothing until this file exists (a recorder that stops reading)
};

int run_subscriber(const SubscriberOptions& o) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(static_cast<long>(o.timeout * 1000));
  transport::Participant participant(participant_options(o.domain, "velos-session-bench-sub"));
  client::SessionView view(participant, client::ViewOptions{o.reliable});
  std::vector<double> latency;
  latency.reserve(4096);
  std::uint64_t first_tick = 0, last_tick = 0;
  view.on_frame = [&](const client::WholeFrame& f) {
    latency.push_back(ms_between(f.stamp_ns, server::monotonic_ns()));
    if (latency.size() == 1) first_tick = f.tick;
    last_tick = f.tick;
  };
  // Discovery is not symmetric: the publisher sends nothing until this side has matched its
  // writers too, and says so in the ready file.
  auto left = [&] { return std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()); };
  const bool matched =
      transport::wait_until([&] { return view.servers() > 0 && view.frame_publishers() > 0; }, left());
  if (!matched) {
    std::fprintf(stderr, "velos-session-bench --subscriber: no publisher matched\n");
    return app::kExitFailure;
  }
  { std::ofstream(o.ready_file) << "ready\n"; }
  if (!o.stall_file.empty())
    transport::wait_until([&] { return fs::exists(o.stall_file); }, left());

  std::optional<Clock::time_point> finished_at;
  bool timed_out = true;
  int servers_max = 0;  // more than one: another session shares the domain, and the figures are void
  while (Clock::now() < deadline) {
    servers_max = std::max({servers_max, view.servers(), view.frame_publishers()});
    if (o.poll_sleep_ms > 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(o.poll_sleep_ms));
      view.poll();
    } else {
      view.wait_and_poll(20ms);
    }
    if (!view.finished()) continue;
    // The last tick may still be on its way (a reliable recorder has it: the publisher waited for
    // its acknowledgment before finishing); a best-effort one may have lost it.
    if (!finished_at) finished_at = Clock::now();
    const bool has_last = view.frame() && view.frame()->tick >= view.session()->tick();
    if (has_last || Clock::now() - *finished_at > 1s) {
      timed_out = false;
      break;
    }
  }
  const json out{{"whole", view.frames().completed()},    {"missed", view.frames().missed()},
                 {"malformed", view.frames().malformed()}, {"first_tick", first_tick},
                 {"last_tick", last_tick},                 {"finished", view.finished()},
                 {"timed_out", timed_out},                 {"servers_max", servers_max},
                 {"latency_ms", percentiles(std::move(latency))}};
  std::printf("%s\n", out.dump().c_str());
  return timed_out ? app::kExitFailure : app::kExitOk;
}

// ---------------------------------------------------------------------------------------------
// Hidden mode --publisher: the crowd, stepped at `rate` against the wall clock and published every
// tick; prints one JSON line.

struct PublisherOptions {
  std::uint32_t domain{test::domain::kSessionBench};
  std::size_t agents{10000};
  double rate{30.0};     // Hz; dt = 1 / rate
  double seconds{20.0};  // of frames
  unsigned threads{1};
  int expect_frames{1};     // best-effort frame subscribers to wait for
  int expect_recorders{0};  // reliable ones
  double ack_timeout{10.0};  // s
  std::vector<std::string> ready_files;
  std::string done_file;  // written when the last tick is out
};

int run_publisher(const PublisherOptions& o) {
  const double dt = 1.0 / o.rate;
  const auto setup0 = Clock::now();
  CrowdOnDeck scene(o.agents, dt, o.threads);
  crowd::Simulation& sim = *scene.sim;
  const double setup_s = std::chrono::duration<double>(Clock::now() - setup0).count();

  transport::Participant participant(participant_options(o.domain, "velos-session-bench-pub"));
  server::SessionPublisher pub(participant);
  SessionInfo info;
  info.scene("session-bench");
  info.dt(dt);
  info.speed(1.0);
  info.agents(static_cast<std::uint32_t>(o.agents));
  info.tick(sim.tick());
  info.status(SessionStatus::SESSION_WAITING);
  pub.publish_session(info);

  const auto match0 = Clock::now();
  const bool ready = transport::wait_until(
      [&] {
        for (const auto& f : o.ready_files)
          if (!fs::exists(f)) return false;
        return pub.frame_subscribers() >= o.expect_frames && pub.recorders() >= o.expect_recorders &&
               pub.session_subscribers() >= o.expect_frames + o.expect_recorders;
      },
      60s);
  if (!ready) {
    std::fprintf(stderr, "velos-session-bench --publisher: %d subscriber(s) not ready within 60 s\n",
                 o.expect_frames + o.expect_recorders);
    return app::kExitFailure;
  }
  const double match_ms = std::chrono::duration<double, std::milli>(Clock::now() - match0).count();

  info.status(SessionStatus::SESSION_RUNNING);
  pub.publish_session(info);
  const auto ticks = static_cast<std::uint64_t>(std::llround(o.seconds * o.rate));
  std::vector<double> step_ms, publish_ms, total_ms;
  step_ms.reserve(ticks);
  publish_ms.reserve(ticks);
  total_ms.reserve(ticks);
  std::uint64_t late = 0;
  int readers_max = 0;  // more than expected: another session's clients share the domain
  const std::uint64_t first_tick = sim.tick() + 1;
  const auto period = std::chrono::duration<double>(dt);
  const auto t0 = Clock::now();
  auto last_info = t0;
  for (std::uint64_t k = 0; k < ticks; ++k) {
    const auto due = t0 + std::chrono::duration_cast<Clock::duration>(period * static_cast<double>(k));
    if (Clock::now() < due) std::this_thread::sleep_until(due);
    else if (k > 0) ++late;
    const std::uint64_t a = server::monotonic_ns();
    sim.step();
    const std::uint64_t b = server::monotonic_ns();
    pub.publish_frame(sim, b);
    if (Clock::now() - last_info > 1s) {  // as the live server does
      info.tick(sim.tick());
      pub.publish_session(info);
      last_info = Clock::now();
    }
    const std::uint64_t c = server::monotonic_ns();
    readers_max = std::max({readers_max, pub.session_subscribers(), pub.frame_subscribers(), pub.recorders()});
    step_ms.push_back(ms_between(a, b));
    publish_ms.push_back(ms_between(b, c));
    total_ms.push_back(ms_between(a, c));
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!o.done_file.empty()) std::ofstream(o.done_file) << "done\n";

  // A recorder must have every tick before it hears that the session is over: wait for its
  // acknowledgments (SessionPublisher::flush covers only the session and the events).
  bool acked = true;
  double ack_ms = 0.0;
  if (o.expect_recorders > 0) {
    const auto ack0 = Clock::now();
    auto* writer = participant.publisher()->lookup_datawriter(transport::kAgentsReliableTopic);
    const auto timeout = eprosima::fastrtps::Duration_t(o.ack_timeout);
    acked = writer && writer->wait_for_acknowledgments(timeout) == ReturnCode_t::RETCODE_OK;
    ack_ms = std::chrono::duration<double, std::milli>(Clock::now() - ack0).count();
  }
  info.tick(sim.tick());
  info.status(SessionStatus::SESSION_FINISHED);
  pub.publish_session(info);
  const auto flush0 = Clock::now();
  const bool flushed = pub.flush(5s);
  const double flush_ms = std::chrono::duration<double, std::milli>(Clock::now() - flush0).count();
  // Stay until the subscribers have left (bounded): what they hold may still refer to this side.
  const bool left = transport::wait_until([&] { return pub.session_subscribers() == 0; }, 15s);

  const auto& st = pub.stats();
  const json out{{"agents", o.agents},
                 {"chunks", pub.last_frame().size()},
                 {"rate_hz", o.rate},
                 {"setup_s", setup_s},
                 {"match_ms", match_ms},
                 {"ticks", ticks},
                 {"first_tick", first_tick},
                 {"last_tick", sim.tick()},
                 {"wall_s", wall_s},
                 {"late_ticks", late},
                 {"failed_writes", st.failed_writes},
                 {"reliable_ticks", st.reliable_frames},
                 {"acked", acked},
                 {"ack_wait_ms", ack_ms},
                 {"flushed", flushed},
                 {"flush_ms", flush_ms},
                 {"subscribers_left", left},
                 {"readers_max", readers_max},
                 {"step_ms", percentiles(std::move(step_ms))},
                 {"publish_ms", percentiles(std::move(publish_ms))},
                 {"step_publish_ms", percentiles(std::move(total_ms))}};
  std::printf("%s\n", out.dump().c_str());
  return app::kExitOk;
}

// ---------------------------------------------------------------------------------------------
// The coordinator: starts the processes of each run and waits for them (bounded, killing
// overruns), then reports.

struct Options {
  bool quick{false};
  std::uint32_t domain{test::domain::kSessionBench};
  double seconds{20.0};           // runs 1 and 2
  std::size_t agents{10000};      // runs 1 and 2
  double rate{30.0};              // runs 1 and 2, Hz
  double recorder_seconds{10.0};  // run 3
  std::size_t recorder_agents{100000};
  double recorder_rate{10.0};     // Hz
  int slow_poll_ms{200};
  unsigned threads{1};
  std::vector<std::string> only;  // run names; empty: all
};

enum class Kind {
  Normal,    // best effort, blocks on the frame reader
  Slow,      // best effort, sleeps slow_poll_ms between polls
  Recorder,      // reliable, blocks on the frame reader
  SlowRecorder,  // reliable, sleeps slow_poll_ms between polls
  Stalled,       // reliable, takes nothing until the publisher's last tick is out
};
const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Normal: return "normal";
    case Kind::Slow: return "slow";
    case Kind::Recorder: return "recorder";
    case Kind::SlowRecorder: return "slow recorder";
    case Kind::Stalled: return "stalled recorder";
  }
  return "?";
}

struct RunSpec {
  std::string name;
  std::size_t agents;
  double rate;     // Hz
  double seconds;  // of frames
  std::vector<Kind> subscribers;
};

json last_json_line(const test::ProcessResult& r) {
  const auto end = r.out.find_last_not_of('\n');
  if (end == std::string::npos) return nullptr;
  const auto newline = r.out.rfind('\n', end);
  const std::size_t start = newline == std::string::npos ? 0 : newline + 1;
  return json::parse(r.out.substr(start, end + 1 - start), nullptr, false);
}

std::string tail(const std::string& s) { return s.size() > 600 ? s.substr(s.size() - 600) : s; }

json run(const RunSpec& spec, const Options& o, const fs::path& self, const fs::path& dir) {
  const std::string domain = std::to_string(o.domain);
  const int subscribers = static_cast<int>(spec.subscribers.size());
  int frames = 0, recorders = 0;
  const std::string done_file = (dir / (spec.name + ".done")).string();
  fs::remove(done_file);
  // Generous bounds: setup (a 100k crowd takes seconds), matching, the run, the acknowledgments.
  // A recorder that falls behind may block every chunk's write for max_blocking_time (20 ms).
  const bool any_recorder = std::any_of(spec.subscribers.begin(), spec.subscribers.end(),
                                        [](Kind k) { return k != Kind::Normal && k != Kind::Slow; });
  const double chunks = std::ceil(static_cast<double>(spec.agents) / static_cast<double>(transport::kAgentsPerChunk));
  const double life = 60.0 + spec.seconds * (any_recorder ? 1.0 + chunks * 0.02 * spec.rate : 1.0) + 60.0;
  std::vector<std::unique_ptr<test::Process>> subs;
  std::vector<std::string> ready;
  for (int i = 0; i < subscribers; ++i) {
    const Kind kind = spec.subscribers[i];
    ready.push_back((dir / (spec.name + "-sub" + std::to_string(i) + ".ready")).string());
    fs::remove(ready.back());
    std::vector<std::string> argv{self.string(), "--subscriber", "--domain", domain, "--timeout",
                                  std::to_string(life), "--ready-file", ready.back(), "--transport", g_transport_name};
    if (kind == Kind::Recorder || kind == Kind::SlowRecorder || kind == Kind::Stalled) {
      argv.emplace_back("--reliable");
      ++recorders;
    } else {
      ++frames;
    }
    if (kind == Kind::Slow || kind == Kind::SlowRecorder) {
      argv.emplace_back("--poll-sleep-ms");
      argv.push_back(std::to_string(o.slow_poll_ms));
    }
    if (kind == Kind::Stalled) {
      argv.emplace_back("--stall-file");
      argv.push_back(done_file);
    }
    subs.push_back(std::make_unique<test::Process>(argv, dir));
  }
  std::vector<std::string> argv{self.string(), "--publisher", "--domain", domain, "--transport", g_transport_name,
                                "--agents", std::to_string(spec.agents), "--rate", std::to_string(spec.rate),
                                "--seconds", std::to_string(spec.seconds), "--threads", std::to_string(o.threads),
                                "--expect-frames", std::to_string(frames),
                                "--expect-recorders", std::to_string(recorders), "--done-file", done_file};
  for (const auto& f : ready) {
    argv.emplace_back("--ready-file");
    argv.push_back(f);
  }
  test::Process publisher(argv, dir);

  json result{{"name", spec.name}, {"ok", true}};
  const auto bound = std::chrono::milliseconds(static_cast<long>(life * 1000));
  const auto p = publisher.wait(bound + 30s);
  auto report = [&](const test::ProcessResult& r, const char* who) {
    json j = last_json_line(r);
    if (r.exit_code != 0 || !j.is_object()) {
      result["ok"] = false;
      std::fprintf(stderr, "velos-session-bench: %s of run %s %s (status %d)\n%s%s\n", who, spec.name.c_str(),
                   r.timed_out ? "timed out, killed" : "failed", r.exit_code, tail(r.err).c_str(), tail(r.out).c_str());
      if (!j.is_object()) j = json::object();
    }
    j["exit_code"] = r.exit_code;
    j["timed_out"] = r.timed_out;
    return j;
  };
  result["publisher"] = report(p, "the publisher");
  json sj = json::array();
  // Once the publisher has ended they have at most a second of grace left; the bound is for a
  // publisher that died early.
  for (std::size_t i = 0; i < subs.size(); ++i) {
    auto s = report(subs[i]->wait(p.exit_code == 0 ? 30s : 5s), "a subscriber");
    s["kind"] = kind_name(spec.subscribers[i]);
    sj.push_back(std::move(s));
  }
  // Another session on the same domain (a second run of this program, or CTest's) would mix its
  // frames, sessions and subscribers with ours.
  bool shared = result["publisher"].value("readers_max", 0) > subscribers;
  for (const auto& s : sj) shared = shared || s.value("servers_max", 0) > 1;
  if (shared) {
    result["ok"] = false;
    std::fprintf(stderr, "velos-session-bench: run %s shared domain %u with another session: its figures are void; "
                 "use another --domain\n", spec.name.c_str(), o.domain);
  }
  result["shared_domain"] = shared;
  result["subscribers"] = std::move(sj);
  return result;
}

void print_run(const json& r, const char* title) {
  const json& p = r["publisher"];
  std::printf("== %s%s\n", title, r["shared_domain"].get<bool>() ? " (VOID: another session shared the domain)" : "");
  if (!p.contains("ticks")) {
    std::printf("   the publisher failed\n");
    return;
  }
  const auto ticks = p["ticks"].get<std::uint64_t>();
  std::printf("   publisher: %zu agents in %zu chunks at %.0f Hz, %llu ticks in %.1f s (%llu late), %llu failed writes",
              p["agents"].get<std::size_t>(), p["chunks"].get<std::size_t>(), num(p, "rate_hz"),
              static_cast<unsigned long long>(ticks), num(p, "wall_s"),
              static_cast<unsigned long long>(p["late_ticks"].get<std::uint64_t>()),
              static_cast<unsigned long long>(p["failed_writes"].get<std::uint64_t>()));
  if (p["reliable_ticks"].get<std::uint64_t>() > 0)
    std::printf(", %llu ticks written whole reliably (acknowledged: %s, waited %.0f ms)",
                static_cast<unsigned long long>(p["reliable_ticks"].get<std::uint64_t>()),
                p["acked"].get<bool>() ? "yes" : "NO", num(p, "ack_wait_ms"));
  std::printf("; session flush %.0f ms\n", num(p, "flush_ms"));
  auto stat = [](const json& j) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "p50 %.2f ms, p99 %.2f ms, max %.2f ms", num(j, "p50"), num(j, "p99"),
                  num(j, "max"));
    return std::string(buf);
  };
  std::printf("   server step+publish per tick: %s (step %s; publish %s)\n", stat(p["step_publish_ms"]).c_str(),
              stat(p["step_ms"]).c_str(), stat(p["publish_ms"]).c_str());
  for (const auto& s : r["subscribers"]) {
    if (!s.contains("whole")) {
      std::printf("   subscriber failed\n");
      continue;
    }
    const auto whole = s["whole"].get<std::uint64_t>();
    std::printf("   %s subscriber: %llu of %llu ticks whole, %llu missed (incomplete), %llu never seen; "
                "e2e %s\n",
                s["kind"].get<std::string>().c_str(), static_cast<unsigned long long>(whole),
                static_cast<unsigned long long>(ticks),
                static_cast<unsigned long long>(s["missed"].get<std::uint64_t>()),
                static_cast<unsigned long long>(ticks > whole + s["missed"].get<std::uint64_t>()
                                                    ? ticks - whole - s["missed"].get<std::uint64_t>()
                                                    : 0),
                stat(s["latency_ms"]).c_str());
  }
}

int run_all(const Options& o) {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const fs::path dir = test::fresh_dir("session-bench");
  auto wanted = [&](const std::string& name) {
    if (o.only.empty()) return name == "latency" || name == "slow" || name == "recorder";
    return std::find(o.only.begin(), o.only.end(), name) != o.only.end();
  };
  json all{{"domain", o.domain}, {"quick", o.quick}, {"load_average_start", load_average()}};
  std::printf("velos-session-bench: domain %u, shared memory, %u simulation thread(s)%s; load average %.2f\n",
              o.domain, o.threads, o.quick ? ", --quick" : "", num(all, "load_average_start"));
  std::fflush(stdout);
  bool ok = true;
  auto target = [](bool met) { return met ? "met" : "NOT met"; };

  if (wanted("latency")) {
    const json r = run({"latency", o.agents, o.rate, o.seconds, {Kind::Normal}}, o, self, dir);
    print_run(r, "1. latency: one subscriber");
    if (r["subscribers"][0].contains("latency_ms")) {
      const double p99 = num(r["subscribers"][0]["latency_ms"], "p99");
      std::printf("   target e2e p99 < 10 ms: %s (%.2f ms)\n", target(p99 < 10.0), p99);
    }
    ok = ok && r["ok"].get<bool>();
    all["latency"] = r;
    std::fflush(stdout);
  }
  if (wanted("slow")) {
    const json r = run({"slow", o.agents, o.rate, o.seconds, {Kind::Normal, Kind::Slow}}, o, self, dir);
    char title[96];
    std::snprintf(title, sizeof title, "2. slow subscriber: one normal and one polling every %d ms", o.slow_poll_ms);
    print_run(r, title);
    if (all.contains("latency")) {
      const json& a = all["latency"]["publisher"]["step_publish_ms"];
      const json& b = r["publisher"]["step_publish_ms"];
      std::printf("   step+publish p50 %.2f -> %.2f ms, p99 %.2f -> %.2f ms (one subscriber -> with the slow one)\n",
                  num(a, "p50"), num(b, "p50"), num(a, "p99"), num(b, "p99"));
    }
    ok = ok && r["ok"].get<bool>();
    all["slow"] = r;
    std::fflush(stdout);
  }
  if (wanted("recorder")) {
    const json r =
        run({"recorder", o.recorder_agents, o.recorder_rate, o.recorder_seconds, {Kind::Recorder}}, o, self, dir);
    print_run(r, "3. recorder: one reliable subscriber");
    if (r["publisher"].contains("ticks") && r["subscribers"][0].contains("whole")) {
      const auto ticks = r["publisher"]["ticks"].get<std::uint64_t>();
      const auto whole = r["subscribers"][0]["whole"].get<std::uint64_t>();
      std::printf("   target every tick whole at the recorder: %s (%llu of %llu)\n", target(whole == ticks),
                  static_cast<unsigned long long>(whole), static_cast<unsigned long long>(ticks));
    }
    ok = ok && r["ok"].get<bool>();
    all["recorder"] = r;
    std::fflush(stdout);
  }
  // Diagnostics, only when asked for: recorders that do not keep up, or at a higher rate.
  const double extra_seconds = std::min(o.seconds, 8.0);
  if (wanted("recorder-fast")) {
    const json r = run({"recorder-fast", o.agents, o.rate, extra_seconds, {Kind::Recorder}}, o, self, dir);
    print_run(r, "4. recorder-fast: run 1's crowd and rate to one reliable subscriber");
    ok = ok && r["ok"].get<bool>();
    all["recorder-fast"] = r;
    std::fflush(stdout);
  }
  if (wanted("slow-recorder")) {
    const json r =
        run({"slow-recorder", o.agents, o.recorder_rate, extra_seconds, {Kind::SlowRecorder}}, o, self, dir);
    char title[120];
    std::snprintf(title, sizeof title,
                  "5. slow-recorder: run 1's crowd at %.0f Hz to a reliable subscriber polling every %d ms",
                  o.recorder_rate, o.slow_poll_ms);
    print_run(r, title);
    ok = ok && r["ok"].get<bool>();
    all["slow-recorder"] = r;
    std::fflush(stdout);
  }
  if (wanted("stalled")) {
    // Long enough to fill both the writer's and the reader's history (32 ticks each).
    const json r = run({"stalled", o.agents, o.recorder_rate, std::min(o.seconds, 10.0), {Kind::Normal, Kind::Stalled}},
                       o, self, dir);
    char title[120];
    std::snprintf(title, sizeof title,
                  "6. stalled: run 1's crowd at %.0f Hz, one normal subscriber and a recorder that takes nothing",
                  o.recorder_rate);
    print_run(r, title);
    ok = ok && r["ok"].get<bool>();
    all["stalled"] = r;
  }
  all["load_average_end"] = load_average();
  all["ok"] = ok;
  std::printf("%s\n", all.dump().c_str());
  if (ok) fs::remove_all(dir);
  return ok ? app::kExitOk : app::kExitFailure;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"velos-session-bench: frame latency, step time under a slow subscriber and a reliable recorder, "
               "between processes over shared memory (or --transport udp-localhost)"};
  Options o;
  app.add_flag("--quick", o.quick, "A short run (about 2 s each): checks that everything works, no figures");
  app.add_option("--domain", o.domain, "DDS domain id of every run (they run one after the other)")
      ->check(CLI::Range(180, 199));
  app.add_option("--seconds", o.seconds, "Frames of the latency and slow-subscriber runs, s")
      ->check(CLI::PositiveNumber);
  app.add_option("--agents", o.agents, "Agents of the latency and slow-subscriber runs")->check(CLI::Range(1, 128000));
  app.add_option("--rate", o.rate, "Ticks per second of the latency and slow-subscriber runs (dt = 1/rate)")
      ->check(CLI::Range(1.0, 1000.0));
  app.add_option("--recorder-seconds", o.recorder_seconds, "Frames of the recorder run, s")->check(CLI::PositiveNumber);
  app.add_option("--recorder-agents", o.recorder_agents, "Agents of the recorder run (at most 64 chunks of 2,000)")
      ->check(CLI::Range(1, 128000));
  app.add_option("--recorder-rate", o.recorder_rate, "Ticks per second of the recorder run")
      ->check(CLI::Range(1.0, 1000.0));
  app.add_option("--slow-poll-ms", o.slow_poll_ms, "The slow subscriber's sleep between polls, ms")
      ->check(CLI::Range(1, 5000));
  app.add_option("--threads", o.threads, "Simulation threads of the publisher")->check(CLI::Range(1, 64));
  bool extras = false;
  app.add_option("--only", o.only,
                 "Only these runs; by default latency, slow and recorder (and with --extras the diagnostics "
                 "recorder-fast, slow-recorder and stalled)")
      ->check(CLI::IsMember({"latency", "slow", "recorder", "recorder-fast", "slow-recorder", "stalled"}));
  app.add_flag("--extras", extras, "Also the diagnostic runs of recorders that fall behind");
  app.add_option("--transport", g_transport_name, "shm (default) or udp-localhost, for every process of every run")
      ->check(CLI::IsMember({"shm", "udp-localhost"}));

  // Hidden: the processes of a run.
  bool subscriber = false, publisher = false;
  SubscriberOptions so;
  PublisherOptions po;
  std::vector<std::string> ready_files;
  int poll_sleep_ms = 0, expect_frames = 1, expect_recorders = 0;
  std::string stall_file, done_file;
  double timeout = 120.0;
  bool reliable = false;
  app.add_flag("--subscriber", subscriber)->group("");
  app.add_flag("--publisher", publisher)->group("");
  app.add_option("--ready-file", ready_files)->group("");
  app.add_option("--poll-sleep-ms", poll_sleep_ms)->group("");
  app.add_option("--timeout", timeout)->group("");
  app.add_option("--expect-frames", expect_frames)->group("");
  app.add_option("--expect-recorders", expect_recorders)->group("");
  app.add_option("--stall-file", stall_file)->group("");
  app.add_option("--done-file", done_file)->group("");
  app.add_flag("--reliable", reliable)->group("");

  return app::cli_main(app, argc, argv, [&] {
    transport::parse_transport(g_transport_name, g_transport);
    if (subscriber) {
      so.domain = o.domain;
      so.reliable = reliable;
      so.poll_sleep_ms = poll_sleep_ms;
      so.timeout = timeout;
      if (ready_files.size() != 1) throw std::invalid_argument("--subscriber takes one --ready-file");
      so.ready_file = ready_files.front();
      so.stall_file = stall_file;
      return run_subscriber(so);
    }
    if (publisher) {
      po.domain = o.domain;
      po.agents = o.agents;
      po.rate = o.rate;
      po.seconds = o.seconds;
      po.threads = o.threads;
      po.expect_frames = expect_frames;
      po.expect_recorders = expect_recorders;
      po.done_file = done_file;
      po.ready_files = ready_files;
      return run_publisher(po);
    }
    if (extras && o.only.empty()) o.only = {"latency", "slow", "recorder", "recorder-fast", "slow-recorder", "stalled"};
    if (o.quick) {
      o.seconds = std::min(o.seconds, 2.0);
      o.recorder_seconds = std::min(o.recorder_seconds, 2.0);
    }
    return run_all(o);
  });
}
