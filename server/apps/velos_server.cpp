// velos-server: the authoritative simulation of a session, over DDS on this host.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <optional>

#include "common/app/CliMain.hpp"
#include "common/scene/SceneLoader.hpp"
#include "idl/transport/Participant.hpp"
#include "server/session/LiveSession.hpp"
#include "server/session/RecordedRun.hpp"
#include "server/session/Replay.hpp"
#include "server/session/SessionHost.hpp"

using namespace velos;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

struct Options {
  std::string scene;
  std::string case_name;
  std::uint64_t seed{0};
  bool seed_given{false};
  std::uint32_t domain{0};
  std::string transport{"shm"};
  std::string discovery_server;
  std::string partition;
  double rate{10.0};
  bool fast{false};
  double speed{1.0};
  int wait_subscribers{0};
  double wait_timeout{10.0};
  bool wait_start{false};
  double client_timeout{5.0};
  unsigned threads{1};
  std::string record;
  std::string replay;
};

transport::ParticipantOptions participant_options(const Options& o) {
  transport::ParticipantOptions po;
  po.domain = o.domain;
  po.name = "velos-server";
  transport::parse_transport(o.transport, po.transport);
  po.discovery_server = o.discovery_server;
  po.partition = o.partition;
  return po;
}

int serve(const Options& o) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (!o.replay.empty()) {
    transport::Participant participant(participant_options(o));
    server::ReplayOptions ro;
    ro.speed = o.fast ? 0.0 : o.speed;
    ro.wait_subscribers = o.wait_subscribers;
    ro.wait_timeout = o.wait_timeout;
    return server::replay_session(o.replay, &participant, ro);
  }
  scene::Scene sc = scene::load_scene(o.scene, o.case_name);
  server::HostOptions ho;
  ho.seed = o.seed_given ? o.seed : sc.seed;
  ho.wait_start = o.wait_start;
  ho.speed = o.fast ? 0.0 : o.speed;
  ho.threads = o.threads;
  server::LiveOptions lo;
  lo.publish_every = server::publish_interval(o.rate, sc.dt);
  lo.wait_subscribers = o.wait_subscribers;
  lo.wait_timeout = o.wait_timeout;
  lo.intake.client_timeout = o.client_timeout;
  if (!o.record.empty()) {
    lo.record = o.record;
    lo.meta = server::recording_meta(sc, ho);
  }
  server::SessionHost host(std::move(sc), ho);
  transport::Participant participant(participant_options(o));
  std::fprintf(stderr, "velos-server: %s%s%s, seed %llu, %zu agents, domain %u (%s)%s\n", host.scene().name.c_str(),
               host.scene().case_name.empty() ? "" : " case ", host.scene().case_name.c_str(),
               static_cast<unsigned long long>(ho.seed), host.sim().crowd().size(), o.domain, o.transport.c_str(),
               o.wait_start ? ", waiting for a designer to start" : "");
  return server::run_live_session(host, participant, lo, g_stop);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"velos-server: the authoritative simulation of a VELOS session, published over DDS on this host.\n"
               "Clients (velos-client) join on the same domain as observers, designers, crew or passenger avatars.",
               "velos-server"};
  Options o;
  app.add_option("scene", o.scene, "Scene file, or a scene folder holding scene.yaml (not with --replay)");
  app.add_option("--case", o.case_name, "Case of the scene to apply");
  app.add_option("--seed", o.seed, "Run seed (default: simulation.seed of the scene)")
      ->each([&](const std::string&) { o.seed_given = true; });
  app.add_option("--domain", o.domain, "DDS domain id (0..232); one per session on a host")->check(CLI::Range(0, 232));
  app.add_option("--transport", o.transport, "shm (shared memory, default) or udp-localhost")
      ->check(CLI::IsMember({"shm", "udp-localhost"}));
  app.add_option("--partition", o.partition,
                 "A DDS partition for the session: sessions on one domain (or one Discovery Server) are kept apart by it");
  app.add_option("--discovery-server", o.discovery_server,
                 "Discover through a Fast DDS Discovery Server at HOST:PORT (sessions across hosts, UDPv4; "
                 "docs/discovery-server.md)")
      ->check([](const std::string& v) {
        transport::DiscoveryServerAddress a;
        std::string why;
        return transport::parse_discovery_server(v, a, &why) ? std::string() : why;
      });
  app.add_option("--rate", o.rate, "Agent frames published per simulated second (default 10)")->check(CLI::Range(0.001, 1e6));
  auto* fast = app.add_flag("--fast", o.fast, "Step as fast as possible instead of in real time");
  auto* realtime = app.add_flag("--realtime", [&](std::int64_t) { o.fast = false; },
                                "Pace simulated time to the wall clock (default)");
  realtime->excludes(fast);
  app.add_option("--speed", o.speed, "Simulated seconds per wall-clock second (default 1)")
      ->check(CLI::Range(0.01, 1000.0))
      ->excludes(fast);
  app.add_option("--record", o.record, "Record the whole session (inputs, frames, events) into this SQLite file");
  app.add_option("--replay", o.replay, "Replay a recorded session: re-simulate it from its inputs, check every frame "
                                       "against the recording and publish it (exit 1 on a difference)")
      ->check(CLI::ExistingFile);
  app.add_flag("--wait-start", o.wait_start, "Wait for a designer's start (velos-client ... do: resume) before stepping");
  app.add_option("--wait-subscribers", o.wait_subscribers, "Start only when this many frame readers (clients, recorders, captures) have matched, with their session and ship readers")
      ->check(CLI::Range(0, 1000));
  app.add_option("--wait-timeout", o.wait_timeout, "Give up waiting for subscribers after this many s")
      ->check(CLI::Range(0.0, 3600.0));
  app.add_option("--client-timeout", o.client_timeout,
                 "Remove a participant (and its avatar) not heard from for this many s (default 5)")
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--threads", o.threads, "Threads for the crowd's step (results do not depend on it)")
      ->check(CLI::Range(1u, 256u));
  return app::cli_main(app, argc, argv, [&] {
    if (o.replay.empty() == o.scene.empty()) {
      std::fprintf(stderr, "velos-server: give a SCENE, or --replay FILE (not both)\nRun with --help for usage.\n");
      return app::kExitBadInput;
    }
    if (!o.record.empty() && !o.replay.empty()) {
      std::fprintf(stderr, "velos-server: --record and --replay do not go together\n");
      return app::kExitBadInput;
    }
    return serve(o);
  });
}
