// velos-soak: a real velos-server on scenes/ropax-deck5-session (case soak), first undisturbed,
// then for a stated session time with: SLOTS shells each running velos-client as a passenger
// CYCLES times (join, walk, leave), all slots at once at each cycle; one subscriber that never
// reads; one client flooding avatar inputs. Prints the tick rate of each window against the
// undisturbed one, the server's resident memory, the joins (attempts, time) and what the
// recording holds against what the clients sent; exits 1 if a check fails (docs/soak.md).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "client/session/SessionClient.hpp"
#include "client/session/SessionView.hpp"
#include "common/app/CliMain.hpp"
#include "idl/transport/Participant.hpp"
#include "tests/bench/SoakAudit.hpp"
#include "tests/support/DomainIds.hpp"
#include "tests/support/ParticipantOn.hpp"
#include "tests/support/Process.hpp"

using namespace velos;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using nlohmann::ordered_json;
namespace fs = std::filesystem;

namespace {

const std::string kScene = VELOS_SOURCE_DIR "/scenes/ropax-deck5-session";

struct Options {
  double session_s{600.0};   ///< wall-clock length of the disturbed session (at speed 1, its session time)
  double baseline_s{60.0};   ///< of the undisturbed one
  double window_s{10.0};     ///< tick rate measured over windows this long
  int slots{20}, cycles{10};
  double stay_s{1.0};        ///< each velos-client stays this long after joining
  double flood_rate{1000.0}; ///< avatar inputs per s from the flooding client (the server takes 60)
  double rate_tolerance{0.10};
  std::uint32_t domain{test::domain::kSoak};
  std::string work;
  std::string json_out;
  bool quick{false};
};

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// The server's resident memory, KiB, and its parts: heap and stacks (anon), pages of files
/// mapped (its code and libraries), shared memory (Fast DDS's segments).
struct Rss {
  long total{-1}, anon{-1}, file{-1}, shmem{-1};
};

Rss rss_of(int pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  Rss r;
  const auto field = [&](const char* name, long& out) {
    if (line.rfind(name, 0) == 0) out = std::stol(line.substr(std::strlen(name)));
  };
  while (std::getline(f, line)) {
    field("VmRSS:", r.total);
    field("RssAnon:", r.anon);
    field("RssFile:", r.file);
    field("RssShmem:", r.shmem);
  }
  return r;
}

using velos::test::on;

/// A frame as the watching observer got it: the server's tick and its stamp of it.
struct Seen {
  std::uint64_t tick;
  std::uint64_t stamp_ns;
};

/// Reads the session's frames in a thread of its own, keeping each one's tick and stamp.
class Watcher {
 public:
  explicit Watcher(std::uint32_t domain) : participant_(on(domain, "soak-watcher")), view_(participant_) {
    view_.on_frame = [this](const client::WholeFrame& f) {
      std::lock_guard lock(mutex_);
      seen_.push_back({f.tick, f.stamp_ns});
    };
    thread_ = std::thread([this] {
      while (!stop_) view_.wait_and_poll(20ms);
    });
  }
  ~Watcher() {
    stop_ = true;
    thread_.join();
  }
  std::vector<Seen> seen() {
    std::lock_guard lock(mutex_);
    return seen_;
  }

 private:
  transport::Participant participant_;
  client::SessionView view_;
  std::mutex mutex_;
  std::vector<Seen> seen_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/// Ticks per second of the server's own clock in consecutive windows of `window_s`, from `skip_s`
/// after the first frame seen: from each window's lowest tick to its highest (frames may arrive
/// out of order), over the time between the server's stamps of them.
std::vector<double> window_rates(const std::vector<Seen>& seen, double window_s, double skip_s) {
  std::vector<double> rates;
  if (seen.size() < 2) return rates;
  const double t0 = static_cast<double>(seen.front().stamp_ns) * 1e-9 + skip_s;
  std::map<long, std::pair<Seen, Seen>> windows;  // window -> (lowest tick, highest tick)
  for (const auto& s : seen) {
    const double t = static_cast<double>(s.stamp_ns) * 1e-9;
    if (t < t0) continue;
    const long w = static_cast<long>((t - t0) / window_s);
    auto [it, fresh] = windows.try_emplace(w, s, s);
    if (s.tick < it->second.first.tick) it->second.first = s;
    if (s.tick > it->second.second.tick) it->second.second = s;
  }
  for (const auto& [w, ends] : windows) {
    const auto& [lo, hi] = ends;
    if (hi.tick > lo.tick && hi.stamp_ns > lo.stamp_ns)
      rates.push_back(static_cast<double>(hi.tick - lo.tick) / (static_cast<double>(hi.stamp_ns - lo.stamp_ns) * 1e-9));
  }
  return rates;
}

ordered_json summary(std::vector<double> v) {
  ordered_json j{{"n", v.size()}};
  if (v.empty()) return j;
  std::sort(v.begin(), v.end());
  j["min"] = v.front();
  j["p50"] = v[v.size() / 2];
  j["p90"] = v[std::min(v.size() - 1, static_cast<std::size_t>(0.9 * static_cast<double>(v.size())))];
  j["max"] = v.back();
  j["mean"] = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  return j;
}

std::vector<std::string> server_argv(const Options& o, const fs::path& recording) {
  return {VELOS_SERVER, kScene, "--case", "soak", "--domain", std::to_string(o.domain), "--record", recording.string()};
}

/// The undisturbed session: the server with only the watcher. Its mean tick rate.
double undisturbed_rate(const Options& o, const fs::path& dir) {
  test::Process server(server_argv(o, dir / "undisturbed.sqlite"), dir / "undisturbed");
  std::vector<Seen> seen;
  {
    Watcher watcher(o.domain);
    std::this_thread::sleep_for(std::chrono::duration<double>(o.baseline_s + 2.0));
    seen = watcher.seen();
  }
  server.terminate();
  const auto result = server.wait(30s);
  if (result.exit_code != 0) throw std::runtime_error("the undisturbed server exited with " + std::to_string(result.exit_code) + ": " + result.err);
  const auto rates = window_rates(seen, o.baseline_s, 1.0);
  if (rates.empty()) throw std::runtime_error("the undisturbed session published no frames");
  return rates.front();
}

/// One velos-client run of a joining slot.
struct JoinRun {
  bool joined{false};
  int exit_code{-1};
  std::string name, failure;
  std::uint32_t participant{0};
  double join_s{0.0};
  int attempts{0};
};

JoinRun run_client(const Options& o, const fs::path& dir, const fs::path& script, const std::string& name) {
  JoinRun r;
  r.name = name;
  const auto res = test::run_process({VELOS_CLIENT, "--domain", std::to_string(o.domain), "--role", "passenger", "--name", name,
                                      "--script", script.string(), "--timeout", "60", "--join-timeout", "20"},
                                     dir, 90s);
  r.exit_code = res.exit_code;
  std::istringstream out(res.out);
  std::string line;
  while (std::getline(out, line)) {
    if (line.empty() || line[0] != '{') continue;
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) continue;
    r.participant = j.value("participant", 0u);
    r.join_s = j.value("join_s", 0.0);
    r.attempts = j.value("join_attempts", 0);
  }
  r.joined = r.participant != 0;
  if (!r.joined || res.exit_code != 0) {
    const auto at = res.err.rfind("velos-client: ");
    r.failure = at == std::string::npos ? res.err : res.err.substr(at);
    while (!r.failure.empty() && r.failure.back() == '\n') r.failure.pop_back();
  }
  return r;
}

/// The client that floods: avatar moves at `rate` per s until stopped, heartbeats between.
class Flooder {
 public:
  Flooder(std::uint32_t domain, double rate) : participant_(on(domain, "soak-flood")), client_(participant_) {
    if (!client_.join("soak-flood", Role::ROLE_PASSENGER, 30s)) throw std::runtime_error("the flooding client could not join: " + client_.failure());
    thread_ = std::thread([this, rate] {
      const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
      auto next = Clock::now(), next_poll = Clock::now();
      for (std::uint64_t k = 0; !stop_; ++k) {
        const double a = 0.01 * static_cast<double>(k);
        if (client_.move(0.5 * std::cos(a), 0.5 * std::sin(a))) ++sent_;
        else ++failed_;
        if (Clock::now() >= next_poll) {
          client_.poll();
          next_poll = Clock::now() + 50ms;
        }
        next += period;
        std::this_thread::sleep_until(next);
      }
    });
  }
  /// Stops sending, then reads for a while: the server's answers to the last inputs.
  void stop() {
    if (stop_.exchange(true)) return;
    if (thread_.joinable()) thread_.join();
    const auto until = Clock::now() + 3s;
    while (Clock::now() < until) client_.wait_and_poll(50ms);
  }
  ~Flooder() { stop(); }
  [[nodiscard]] std::uint32_t participant() const { return client_.participant_id(); }
  [[nodiscard]] std::uint64_t sent() const { return sent_; }
  [[nodiscard]] std::uint64_t failed() const { return failed_; }
  [[nodiscard]] std::uint64_t rejections_seen() const { return client_.rejections(); }
  [[nodiscard]] std::uint64_t refused_seen() const { return client_.refused_inputs(); }

 private:
  transport::Participant participant_;
  client::SessionClient client_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> sent_{0}, failed_{0};
  std::thread thread_;
};

struct RssSample {
  double t;
  Rss rss;
};

int run(const Options& o) {
  const fs::path dir = o.work.empty() ? test::fresh_dir("velos-soak") : fs::path(o.work);
  fs::create_directories(dir);
  std::fprintf(stderr, "velos-soak: work folder %s; domain %u\n", dir.c_str(), o.domain);

  {
    // Another session on the domain (a soak killed before its server) would mix its frames in.
    transport::Participant probe(on(o.domain, "soak-probe"));
    client::SessionView view(probe);
    if (transport::wait_until([&] { view.poll(); return view.servers() > 0; }, 3s))
      throw std::runtime_error("a session is already running on domain " + std::to_string(o.domain) +
                               ": stop it (pkill velos-server) or give --domain another id");
  }
  std::fprintf(stderr, "velos-soak: the undisturbed session, %.0f s\n", o.baseline_s);
  const double undisturbed = undisturbed_rate(o, dir);
  std::fprintf(stderr, "velos-soak: undisturbed: %.3f ticks/s\n", undisturbed);

  const fs::path recording = dir / "soak.sqlite";
  const fs::path script = dir / "walk.yaml";
  std::ofstream(script) << "- do: go to 2.0 0.0\n- wait: " << o.stay_s << "\n";

  std::fprintf(stderr, "velos-soak: the disturbed session, %.0f s: %d slots x %d joins, a silent subscriber, a flood of %.0f inputs/s\n",
               o.session_s, o.slots, o.cycles, o.flood_rate);
  test::Process server(server_argv(o, recording), dir / "server");
  const auto t0 = Clock::now();
  std::vector<RssSample> rss;
  std::atomic<bool> stop_sampling{false};
  std::thread sampler([&] {
    while (!stop_sampling) {
      rss.push_back({seconds_since(t0), rss_of(server.pid())});
      std::this_thread::sleep_for(1s);
    }
  });

  std::optional<Watcher> watcher;
  watcher.emplace(o.domain);
  // Subscribes to everything a reliable recorder does, and never takes a sample.
  transport::Participant silent_participant(on(o.domain, "soak-silent"));
  client::ViewOptions reliable;
  reliable.reliable_frames = true;
  client::SessionView silent(silent_participant, reliable);
  Flooder flood(o.domain, o.flood_rate);
  const double flood_from = seconds_since(t0);

  std::vector<JoinRun> runs(static_cast<std::size_t>(o.slots * o.cycles));
  std::atomic<int> done{0};
  const double period = o.session_s / o.cycles;
  {
    std::vector<std::thread> slots;
    for (int s = 0; s < o.slots; ++s)
      slots.emplace_back([&, s] {
        for (int k = 0; k < o.cycles; ++k) {
          std::this_thread::sleep_until(t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(k * period + 1.0)));
          auto& r = runs[static_cast<std::size_t>(k * o.slots + s)];
          r = run_client(o, dir / "clients", script, "soak-" + std::to_string(s) + "-" + std::to_string(k));
          if (++done % std::max(1, o.slots) == 0)
            std::fprintf(stderr, "velos-soak: %.0f s: %d of %d joins done\n", seconds_since(t0), done.load(), o.slots * o.cycles);
        }
      });
    for (auto& t : slots) t.join();
  }
  std::this_thread::sleep_until(t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.session_s)));
  flood.stop();
  const auto seen = watcher->seen();
  watcher.reset();
  // The memory checks judge the session; what the server takes while it shuts down (the last
  // commits of the recording, its report) is printed apart.
  const double ended_at = seconds_since(t0);
  server.terminate();
  const auto server_result = server.wait(60s);
  stop_sampling = true;
  sampler.join();

  // The checks.
  const auto audit = soak::audit_recording(recording);
  const auto account = soak::account_flood(audit, flood.participant(), flood.sent());
  int failed_joins = 0, unrecorded_joins = 0, unrecorded_leaves = 0, client_failures = 0;
  std::map<std::uint32_t, std::size_t> visits_of;  // participant id -> client runs that got in as it
  std::vector<double> join_s, attempts_hist(8, 0.0);
  ordered_json failures = ordered_json::array();
  for (const auto& r : runs) {
    if (!r.joined) {
      ++failed_joins;
      failures.push_back(r.name + ": " + r.failure);
      continue;
    }
    if (r.exit_code != 0) {
      ++client_failures;
      failures.push_back(r.name + ": " + r.failure);
    }
    join_s.push_back(r.join_s);
    attempts_hist[static_cast<std::size_t>(std::clamp(r.attempts, 0, 7))] += 1;
    if (!audit.joins.count(r.name)) ++unrecorded_joins;
    ++visits_of[r.participant];
  }
  // Ids are reused: each visit under an id needs a leave or a time-out of that id recorded.
  for (const auto& [id, visits] : visits_of) {
    const std::size_t recorded = audit.left.count(id) + audit.timed_out.count(id);
    if (visits > recorded) unrecorded_leaves += static_cast<int>(visits - recorded);
  }
  {
    std::ofstream csv(dir / "frames-seen.csv");
    csv << "tick,stamp_ns\n";
    for (const auto& f : seen) csv << f.tick << ',' << f.stamp_ns << '\n';
  }
  const auto rates = window_rates(seen, o.window_s, 2.0);
  double worst = 0.0;
  for (double r : rates) worst = std::max(worst, std::abs(r / undisturbed - 1.0));
  long rss_first_minute = 0, rss_after = 0, rss_end = 0, rss_shutdown = 0;
  {
    std::ofstream csv(dir / "server-rss.csv");
    csv << "s,rss_kib,anon_kib,file_kib,shmem_kib,phase\n";
    for (const auto& s : rss) {
      const bool session = s.t < ended_at;
      csv << s.t << ',' << s.rss.total << ',' << s.rss.anon << ',' << s.rss.file << ',' << s.rss.shmem << ','
          << (session ? "session" : "shutdown") << '\n';
      long& peak = !session ? rss_shutdown : s.t <= 60.0 ? rss_first_minute : rss_after;
      peak = std::max(peak, s.rss.total);
      if (session) rss_end = s.rss.total;
    }
  }
  const bool long_enough = o.session_s > 120.0;
  // The heap's floor (the lowest RssAnon of each whole minute of the session): where a leak shows,
  // a join's memory that is never given back. Over the second half, and not before minute 5 (the
  // warm-up of the first bursts: docs/soak.md), the floor may rise at most kHeapSettled: the leak
  // found before ids were reused (1 KiB a join, 20 joins a minute) raised it about 100 KiB in 5
  // minutes; a settled server, 4-20 KiB. A session of fewer than 8 minutes is not judged on it.
  constexpr long kHeapSettled = 32;  // KiB
  std::vector<long> heap_floor;  // KiB, by minute
  for (const auto& s : rss) {
    if (s.t >= ended_at || s.t < 1.0) continue;  // the first second is the server starting
    const auto minute = static_cast<std::size_t>(s.t / 60.0);
    if (minute >= static_cast<std::size_t>(ended_at / 60.0)) break;  // whole minutes only
    if (heap_floor.size() <= minute) heap_floor.resize(minute + 1, std::numeric_limits<long>::max());
    heap_floor[minute] = std::min(heap_floor[minute], s.rss.anon);
  }
  constexpr std::size_t kSettledFrom = 5;  // minute
  const bool heap_judged = heap_floor.size() >= 8;
  long heap_rise = 0;
  if (!heap_floor.empty()) {
    const std::size_t from = std::min(heap_floor.size() - 1, std::max(kSettledFrom, heap_floor.size() / 2));
    heap_rise = heap_floor.back() - heap_floor[from];
  }

  ordered_json j;
  j["session_s"] = o.session_s;
  j["undisturbed_ticks_per_s"] = undisturbed;
  j["window_s"] = o.window_s;
  j["ticks_per_s"] = summary(rates);
  j["worst_deviation"] = worst;
  ordered_json series = ordered_json::array();  // every 30 s: [s, MiB]
  for (std::size_t k = 0; k < rss.size(); k += 30) series.push_back({std::round(rss[k].t), static_cast<double>(rss[k].rss.total) / 1024.0});
  j["server_heap_floor_kib"] = heap_floor;
  j["server_heap_rise_second_half_kib"] = heap_rise;
  j["server_heap_rise_judged"] = heap_judged;
  j["server_rss_mib"] = {{"first_minute_max", static_cast<double>(rss_first_minute) / 1024.0},
                         {"after_first_minute_max", static_cast<double>(rss_after) / 1024.0},
                         {"end", static_cast<double>(rss_end) / 1024.0},
                         {"shutdown_max", static_cast<double>(rss_shutdown) / 1024.0},
                         {"every_30_s", series}};
  ordered_json by_attempts;
  for (std::size_t k = 1; k < attempts_hist.size(); ++k)
    if (attempts_hist[k] > 0) by_attempts[std::to_string(k)] = attempts_hist[k];
  j["joins"] = {{"runs", runs.size()}, {"failed", failed_joins}, {"clients_failing_after_joining", client_failures},
                {"join_s", summary(join_s)}, {"by_attempts", by_attempts}};
  j["flood"] = {{"participant", flood.participant()}, {"from_s", flood_from}, {"sent", account.sent}, {"write_failures", flood.failed()},
                {"recorded", account.recorded}, {"refused_recorded", account.rejected},
                {"notices_seen_by_client", flood.rejections_seen()}, {"refused_seen_by_client", flood.refused_seen()},
                {"lost", account.lost()}, {"duplicates", account.duplicates}};
  j["recording"] = {{"file", recording.string()}, {"bytes", fs::exists(recording) ? fs::file_size(recording) : 0}, {"inputs", audit.inputs},
                    {"events", audit.events}, {"joins_not_recorded", unrecorded_joins},
                    {"leaves_not_recorded", unrecorded_leaves}, {"damage", audit.damage}};
  j["server_exit"] = server_result.exit_code;
  ordered_json said = ordered_json::array();
  std::istringstream err(server_result.err);
  long long server_applied = -1;
  for (std::string line; std::getline(err, line);) {
    if (line.find("finished at tick") != std::string::npos || line.find("not sent to a recorder") != std::string::npos ||
        line.find("recording") != std::string::npos || line.find("inputs applied") != std::string::npos)
      said.push_back(line);
    if (const auto at = line.find(" inputs applied"); at != std::string::npos)
      server_applied = std::atoll(line.substr(line.rfind(' ', at - 1) + 1).c_str());
  }
  j["server_said"] = said;
  j["recording"]["server_applied"] = server_applied;
  j["recording"]["inputs_applied"] = audit.applied;
  if (!failures.empty()) j["failures"] = failures;

  std::vector<std::string> failed;
  if (server_result.exit_code != 0) failed.push_back("the server exited with " + std::to_string(server_result.exit_code));
  if (failed_joins > 0) failed.push_back(std::to_string(failed_joins) + " joins failed");
  if (client_failures > 0) failed.push_back(std::to_string(client_failures) + " clients failed after joining");
  if (unrecorded_joins > 0 || unrecorded_leaves > 0) failed.push_back("joins or leaves missing from the recording");
  // Every input the server took in is in the recording. What the flooder's own writer gave up
  // (its history of 1,024 unacknowledged inputs overflowing while the server's reader, which holds
  // 128 a participant, was full) never reached the server: "lost" is printed, not judged.
  if (server_applied < 0 || static_cast<std::size_t>(server_applied) != audit.applied)
    failed.push_back("the recording does not hold every input the server applied");
  if (account.lost() < 0 || account.duplicates > 0) failed.push_back("flood inputs recorded twice, or more recorded than sent");
  if (!audit.damage.empty()) failed.push_back("the recording is damaged: " + audit.damage);
  // A short run shares the machine with other tests: its rate and memory are printed, not judged.
  if (!o.quick) {
    if (rates.empty() || worst > o.rate_tolerance) failed.push_back("the tick rate left the tolerance");
    if (long_enough && heap_judged && heap_rise > kHeapSettled)
      failed.push_back("the server's heap grew by " + std::to_string(heap_rise) + " KiB over the second half of the session (a leak)");
  }
  j["failed_checks"] = failed;
  j["ok"] = failed.empty();

  std::printf("%s\n", j.dump(2).c_str());
  if (!o.json_out.empty()) std::ofstream(o.json_out) << j.dump(2) << "\n";
  for (const auto& f : failed) std::fprintf(stderr, "velos-soak: FAILED: %s\n", f.c_str());
  return failed.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"velos-soak: a session soaked with joins and leaves, a subscriber that never reads and a flooding client, "
               "against the same session undisturbed; prints its figures as JSON, exits 1 if a check fails (docs/soak.md)",
               "velos-soak"};
  Options o;
  app.add_option("--seconds", o.session_s, "Length of the disturbed session, s (default 600)")->check(CLI::Range(10.0, 86400.0));
  app.add_option("--baseline", o.baseline_s, "Length of the undisturbed session, s (default 60)")->check(CLI::Range(5.0, 3600.0));
  app.add_option("--window", o.window_s, "Tick rate measured over windows of this many s (default 10)")->check(CLI::Range(1.0, 600.0));
  app.add_option("--slots", o.slots, "Shells running velos-client at once (default 20)")->check(CLI::Range(1, 100));
  app.add_option("--cycles", o.cycles, "velos-client runs of each shell (default 10)")->check(CLI::Range(1, 1000));
  app.add_option("--stay", o.stay_s, "s each velos-client stays after joining (default 1)")->check(CLI::Range(0.0, 60.0));
  app.add_option("--flood-rate", o.flood_rate, "Avatar inputs per s of the flooding client (default 1000)")->check(CLI::Range(1.0, 100000.0));
  app.add_option("--tolerance", o.rate_tolerance, "Largest relative deviation of a window's tick rate (default 0.10)")->check(CLI::Range(0.0, 1.0));
  app.add_option("--domain", o.domain, "DDS domain id (default 138)")->check(CLI::Range(0, 232));
  app.add_option("--work", o.work, "Folder for the recordings and the clients' output (default: a fresh one under /tmp)");
  app.add_option("--json", o.json_out, "Also write the figures to this file");
  app.add_flag("--quick", o.quick,
               "A short run for CI: 40 s, 5 slots x 3 joins, 10 s undisturbed; its rate and memory are printed, not judged");
  return app::cli_main(app, argc, argv, [&] {
    if (o.quick) {
      o.session_s = 40.0;
      o.baseline_s = 10.0;
      o.slots = 5;
      o.cycles = 3;
      o.flood_rate = 500.0;
    }
    return run(o);
  });
}
