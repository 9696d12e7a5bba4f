// velos-gateway-bench: a real velos-server with N agents at 30 Hz, first alone, then with
// velos-gateway relaying it to B WebSocket clients (the page's protocol). Prints, for each N:
// the session's tick rate and the server's CPU time per tick without and with the gateway, the
// frames and bytes per second each browser got, and the latency from the server's tick (its
// stamp) to a browser's receipt. Optionally (--page) the frames per second the page draws in
// headless Chromium (tests/web/bench_page.mjs). Figures in docs/performance.md.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "client/session/SessionView.hpp"
#include "common/app/CliMain.hpp"
#include "idl/transport/Participant.hpp"
#include "tests/support/DomainIds.hpp"
#include "tests/support/LiveGateway.hpp"
#include "tests/support/OpenDeckScene.hpp"
#include "tests/support/Process.hpp"
#include "tests/support/WebSocketClient.hpp"

using namespace velos;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

double cpu_seconds(int pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string s((std::istreambuf_iterator<char>(f)), {});
  const auto paren = s.rfind(')');
  if (paren == std::string::npos) return std::nan("");
  std::istringstream in(s.substr(paren + 2));
  std::string field;
  double utime = 0, stime = 0;
  for (int i = 3; in >> field; ++i) {
    if (i == 14) utime = std::stod(field);
    if (i == 15) {
      stime = std::stod(field);
      break;
    }
  }
  return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double monotonic_ms() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

json percentiles(std::vector<double> v) {
  json j{{"n", v.size()}};
  if (v.empty()) return j;
  std::sort(v.begin(), v.end());
  auto rank = [&](double p) { return v[std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))), 1, v.size()) - 1]; };
  j["p50"] = rank(0.5);
  j["p99"] = rank(0.99);
  j["max"] = v.back();
  return j;
}

/// The session's tick rate and the server's CPU per tick over `seconds`, from the frames an
/// observer reads: ticks between the first and last frame over the time between the server's
/// stamps of them (its own clock: what it produced, whatever the reader's delays).
json session_rate(std::uint32_t domain, int server_pid, double seconds) {
  transport::ParticipantOptions po;
  po.domain = domain;
  po.name = "velos-gateway-bench";
  transport::Participant participant(po);
  client::SessionView view(participant);
  const bool running = transport::wait_until([&] { view.poll(); return view.frames_received() > 10; }, 60s);
  if (!running) return {{"error", "no frames"}};
  std::this_thread::sleep_for(2s);  // past the start
  std::optional<client::WholeFrame> first, last;
  view.on_frame = [&](const client::WholeFrame& f) {
    if (!first) first = f;
    last = f;
  };
  view.poll();
  first.reset();
  const double cpu0 = cpu_seconds(server_pid);
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  while (Clock::now() < until) view.wait_and_poll(20ms);
  const double cpu = cpu_seconds(server_pid) - cpu0;
  if (!first || !last || last->tick == first->tick) return {{"error", "no frames in the window"}};
  const double span = static_cast<double>(last->stamp_ns - first->stamp_ns) * 1e-9;
  const auto ticks = static_cast<double>(last->tick - first->tick);
  return {{"ticks_per_s", ticks / span}, {"server_cpu_ms_per_tick", 1e3 * cpu / ticks}, {"server_cpu_share", cpu / seconds}};
}

struct BrowserFigures {
  std::uint64_t frames{0}, bytes{0};
  std::vector<double> latency_ms;
  double first_ms{0}, last_ms{0};  // receipt of the first and last frame (CLOCK_MONOTONIC)
};

void read_as_browser(std::uint16_t port, const std::string& target, const std::atomic<bool>& stop, BrowserFigures& out) {
  test::WebSocketClient c(port, target);
  while (!stop) {
    const auto m = c.read(2s);
    if (!m) break;
    if (!m->binary) continue;
    const double at = monotonic_ms();
    const auto f = test::decode_browser_frame(m->data);
    if (out.frames++ == 0) out.first_ms = at;
    else out.bytes += m->data.size();  // what came after the first frame, over the time after it
    out.last_ms = at;
    out.latency_ms.push_back(at - f.server_ms);
  }
}

json run_case(std::size_t n, int browsers, double seconds, double rate, bool page) {
  const fs::path dir = test::fresh_dir("gateway-bench-" + std::to_string(n));
  const fs::path scene = test::write_open_deck_scene(dir / "scene", n, rate);
  const std::uint32_t domain = test::domain::kGatewayBench;
  const std::vector<std::string> server_args{"--rate", std::to_string(rate)};
  json out{{"agents", n}, {"browsers", browsers}, {"rate_hz", rate}, {"seconds", seconds}};

  std::fprintf(stderr, "velos-gateway-bench: %zu agents, the server alone ...\n", n);
  {
    std::vector<std::string> argv{VELOS_SERVER, scene.string(), "--domain", std::to_string(domain)};
    argv.insert(argv.end(), server_args.begin(), server_args.end());
    test::Process server(argv, dir);
    out["alone"] = session_rate(domain, server.pid(), seconds);
    server.terminate();
    server.wait(20s);
  }
  std::fprintf(stderr, "velos-gateway-bench: %zu agents, through the gateway to %d browsers ...\n", n, browsers);
  test::LiveGatewayOptions o;
  o.scene = scene.string();
  o.domain = domain;
  o.server_args = server_args;
  o.record = false;
  test::LiveGateway g("gateway-bench-live-" + std::to_string(n), o);
  std::atomic<bool> stop{false};
  std::vector<BrowserFigures> figures(static_cast<std::size_t>(browsers));
  std::vector<std::thread> readers;
  for (int b = 0; b < browsers; ++b)
    readers.emplace_back([&, b] { read_as_browser(g.port(), g.ws_target("observer"), stop, figures[static_cast<std::size_t>(b)]); });
  out["through_gateway"] = session_rate(domain, g.server_pid(), seconds);
  stop = true;
  for (auto& t : readers) t.join();
  // The page after the rest: software GL in Chromium takes both cores, and would move the figures above.
  json page_fps;
  if (page) {
    const std::string url = "http://127.0.0.1:" + std::to_string(g.port()) + "/?token=" + g.token("observer");
    const auto r = test::run_process({"/usr/bin/env", "node", VELOS_SOURCE_DIR "/tests/web/bench_page.mjs", url, "--camera", "overview"},
                                     dir, 120s);
    page_fps = r.out + r.err;
  }
  json per_browser = json::array();
  std::vector<double> all_latency;
  for (const auto& f : figures) {
    const double span = (f.last_ms - f.first_ms) / 1e3;
    per_browser.push_back({{"frames_per_s", f.frames > 1 ? static_cast<double>(f.frames - 1) / span : 0.0},
                           {"MB_per_s", f.frames > 1 ? static_cast<double>(f.bytes) / 1e6 / span : 0.0}});
    all_latency.insert(all_latency.end(), f.latency_ms.begin(), f.latency_ms.end());
  }
  out["browsers_got"] = per_browser;
  out["latency_ms"] = percentiles(all_latency);
  if (page) out["page"] = page_fps;
  const double alone = out["alone"].value("ticks_per_s", 0.0), with = out["through_gateway"].value("ticks_per_s", 0.0);
  std::printf("agents=%zu browsers=%d: ticks/s alone %.2f, with the gateway %.2f (%+.1f%%); server CPU/tick %.2f -> %.2f ms; "
              "per browser %.1f frames/s, %.2f MB/s; latency tick->browser p50 %.1f ms, p99 %.1f ms\n",
              n, browsers, alone, with, alone > 0 ? 100.0 * (with - alone) / alone : 0.0,
              out["alone"].value("server_cpu_ms_per_tick", 0.0), out["through_gateway"].value("server_cpu_ms_per_tick", 0.0),
              per_browser.empty() ? 0.0 : per_browser[0]["frames_per_s"].get<double>(),
              per_browser.empty() ? 0.0 : per_browser[0]["MB_per_s"].get<double>(), out["latency_ms"].value("p50", 0.0),
              out["latency_ms"].value("p99", 0.0));
  if (page) std::printf("%s\n", page_fps.get<std::string>().c_str());
  std::fflush(stdout);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"velos-gateway-bench: a real session through velos-gateway to WebSocket clients: tick rate, bandwidth, latency",
               "velos-gateway-bench"};
  std::vector<std::size_t> agents{2000, 10000};
  int browsers = 4;
  double seconds = 15.0, rate = 30.0;
  bool page = false;
  app.add_option("--agents", agents, "Crowd sizes, one case each (default 2000 10000)")->check(CLI::Range(1, 200000));
  app.add_option("--browsers", browsers, "WebSocket clients (default 4)")->check(CLI::Range(1, 64));
  app.add_option("--seconds", seconds, "Measured window of each case (default 15)")->check(CLI::Range(1.0, 600.0));
  app.add_option("--rate", rate, "Ticks and frames per second (default 30)")->check(CLI::Range(1.0, 120.0));
  app.add_flag("--page", page, "Also measure the page's frames per second in headless Chromium (tests/web/bench_page.mjs)");
  return app::cli_main(app, argc, argv, [&] {
    json all = json::array();
    for (std::size_t n : agents) all.push_back(run_case(n, browsers, seconds, rate, page));
    std::printf("%s\n", all.dump().c_str());
    return 0;
  });
}
