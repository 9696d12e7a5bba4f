// velos-client: a headless client. Joins a session on this host with a role, runs a script
// against it (for CI) or follows it, and prints a JSON summary line at the end.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "idl/transport/TransportOption.hpp"
#include "client/script/Script.hpp"
#include "client/script/ScriptRunner.hpp"
#include "client/session/JoiningClient.hpp"
#include "client/session/ScriptedSession.hpp"
#include "client/session/SessionClient.hpp"
#include "common/app/CliMain.hpp"
#include "idl/transport/AgentCodes.hpp"
#include "idl/transport/Invitation.hpp"
#include "idl/transport/Names.hpp"

using namespace velos;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  std::uint32_t domain{0};
  std::string name{"observer"};
  std::string role{"observer"};
  std::string transport{"shm"};
  std::string discovery_server;
  std::string partition;
  std::string script;
  std::string frames_out;
  bool follow{false};
  bool reliable{false};
  double timeout{120.0};
  double join_timeout{10.0};
  std::string secure;
  bool name_given{false}, role_given{false};
};

void print_follow_line(const client::SessionView& v, const client::WholeFrame& f) {
  std::size_t moving = 0, arrived = 0, mii = 0, avatars = 0;
  for (const auto& a : f.agents) {
    namespace status = transport::agent_status;
    if (a.flags() & transport::agent_flag::kAvatar) {
      ++avatars;
      continue;
    }
    moving += a.status() == status::kMoving;
    mii += a.status() == status::kInterrupted;
    arrived += a.status() == status::kArrived;
  }
  const auto& s = v.session();
  std::printf("t=%.1fs tick=%llu %s agents=%zu moving=%zu mii=%zu arrived=%zu avatars=%zu participants=%zu\n", f.sim_time,
              static_cast<unsigned long long>(f.tick), s ? transport::session_status_name(s->status()) : "?", f.agents.size() - avatars, moving,
              mii, arrived, avatars, s ? s->participants().size() : std::size_t{0});
  std::fflush(stdout);
}

int run(Options o) {
  std::optional<transport::Invitation> invitation;
  if (!o.secure.empty()) {
    invitation = transport::load_invitation(o.secure);
    if (!invitation->person_role())
      throw scene::InputError(o.secure, 0, 0, "the invitation of the " + invitation->role + ", not of a person",
                              "a person's invitation folder (velos-invite add DIR NAME ROLE)");
    // The invitation says who and what; the server refuses another role anyway.
    if (o.role_given && o.role != invitation->role)
      throw scene::InputError(o.secure, 0, 0, "this invitation is a " + invitation->role + "'s, not a " + o.role + "'s",
                              "--role " + invitation->role + " (or no --role), or a " + o.role + "'s invitation");
    if (!o.name_given) o.name = invitation->name;
    if (!o.role_given) o.role = invitation->role;
  }
  Role role{};
  client::parse_role(o.role, role);
  std::optional<client::script::Script> script;
  if (!o.script.empty()) script = client::script::load_script(o.script);  // bad script: status 2, before joining

  transport::ParticipantOptions po;
  po.domain = o.domain;
  po.name = o.name;
  transport::parse_transport(o.transport, po.transport);
  po.discovery_server = o.discovery_server;
  po.partition = o.partition;
  if (invitation) po.security = invitation->files;
  client::ViewOptions vo;
  vo.reliable_frames = o.reliable;

  std::unique_ptr<std::ofstream> frames_csv;
  if (!o.frames_out.empty()) {
    frames_csv = std::make_unique<std::ofstream>(o.frames_out);
    if (!*frames_csv) throw std::runtime_error("cannot write " + o.frames_out);
    *frames_csv << "tick,t,agent,deck,x,y,vx,vy,status,flags\n";
  }
  auto next_line = Clock::now();
  // A retried join makes a new SessionClient: each one gets the frame callback.
  client::JoiningClient joining(po, vo, [&](client::SessionClient& c) {
    c.view().on_frame = [&](const client::WholeFrame& f) {
      if (frames_csv) {
        char buf[160];
        for (const auto& a : f.agents) {
          // %.9g: a float printed so that reading it back gives the same float.
          std::snprintf(buf, sizeof buf, "%llu,%.17g,%u,%u,%.9g,%.9g,%.9g,%.9g,%u,%u\n", static_cast<unsigned long long>(f.tick),
                        f.sim_time, a.id(), a.deck(), a.x(), a.y(), a.vx(), a.vy(), a.status(), a.flags());
          *frames_csv << buf;
        }
      }
      if (o.follow && Clock::now() >= next_line) {
        print_follow_line(c.view(), f);
        next_line = Clock::now() + std::chrono::seconds(1);
      }
    };
  });

  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.timeout));
  const auto join_start = Clock::now();
  if (!joining.join(o.name, role, std::chrono::milliseconds(static_cast<long>(std::min(o.join_timeout, o.timeout) * 1000)))) {
    std::fprintf(stderr, "velos-client: cannot join on domain %u: %s (%d attempt%s)\n", o.domain, joining.failure().c_str(),
                 joining.attempts(), joining.attempts() == 1 ? "" : "s");
    return app::kExitFailure;
  }
  client::SessionClient& client = joining.client();
  const double join_s = std::chrono::duration<double>(Clock::now() - join_start).count();
  std::fprintf(stderr, "velos-client: joined as participant %u (%s)%s%s\n", client.participant_id(), o.role.c_str(),
               client.avatar() >= 0 ? (", avatar agent " + std::to_string(client.avatar())).c_str() : "",
               joining.attempts() > 1 ? (", at attempt " + std::to_string(joining.attempts())).c_str() : "");

  int status = app::kExitOk;
  std::string message;
  if (script) {
    client::ScriptedSession session(client);
    const auto result = client::script::run_script(*script, session, deadline,
                                                   [](const std::string& line) { std::fprintf(stderr, "velos-client: %s\n", line.c_str()); });
    if (!result.ok) {
      status = app::kExitFailure;
      message = result.message;
      std::fprintf(stderr, "velos-client: %s\n", result.message.c_str());
    }
  } else {
    while (!client.view().finished() && Clock::now() < deadline) client.wait_and_poll(std::chrono::milliseconds(50));
    if (!client.view().finished()) {
      status = app::kExitFailure;
      message = "the session did not finish within the timeout";
      std::fprintf(stderr, "velos-client: %s (%.1f s)\n", message.c_str(), o.timeout);
    }
  }
  client.poll();
  const std::uint32_t participant_id = client.participant_id();
  if (!client.view().finished()) client.leave();
  if (frames_csv) frames_csv->flush();

  nlohmann::ordered_json j;
  j["name"] = o.name;
  j["role"] = o.role;
  j["domain"] = o.domain;
  j["participant"] = participant_id;
  j["join_s"] = join_s;
  j["join_attempts"] = joining.attempts();
  j["frames"] = client.view().frames_received();
  j["frames_missed"] = client.view().frames().missed();
  j["events"] = client.view().events_received();
  j["rejected"] = client.rejections();
  if (!client.last_rejection().empty()) j["last_rejection"] = client.last_rejection();
  if (const auto& s = client.view().session()) {
    j["scene"] = s->scene();
    j["status"] = transport::session_status_name(s->status());
    j["final_tick"] = s->tick();
    j["sim_time_s"] = s->sim_time();
    j["agents"] = s->agents();
    j["arrived"] = s->arrived();
  }
  if (client.view().frame()) j["last_frame_tick"] = client.view().frame()->tick;
  j["ok"] = status == app::kExitOk;
  if (!message.empty()) j["failure"] = message;
  std::printf("%s\n", j.dump().c_str());
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"velos-client: joins a VELOS session on this host over DDS as an observer, designer, crew member or "
               "passenger avatar. With --script it runs a timeline of actions and expectations (docs/client-scripts.md) "
               "and exits 1 if one fails; without, it follows the session until it finishes. Prints a JSON summary line.",
               "velos-client"};
  Options o;
  app.add_option("--domain", o.domain, "DDS domain id of the session (0..232)")->check(CLI::Range(0, 232));
  app.add_option("--name", o.name, "Participant name (in a secure session the server uses the invitation's)")
      ->each([&](const std::string&) { o.name_given = true; });
  app.add_option("--role", o.role, "observer, designer, crew or passenger (default: observer, or the invitation's)")
      ->check(CLI::IsMember({"observer", "designer", "crew", "passenger"}))
      ->each([&](const std::string&) { o.role_given = true; });
  app.add_option("--secure", o.secure,
                 "Join a secure session (DDS Security) with this invitation folder of tools/velos-invite "
                 "(velos-invite add DIR NAME ROLE makes DIR/people/NAME; docs/security.md)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--transport", o.transport, transport::kTransportOptionHelp)
      ->check(CLI::IsMember({"shm", "udp-localhost"}));
  app.add_option("--partition", o.partition,
                 "A DDS partition for the session: sessions on one domain (or one Discovery Server) are kept apart by it");
  app.add_option("--discovery-server", o.discovery_server,
                 "Discover through a Fast DDS Discovery Server at HOST:PORT (docs/discovery-server.md)")
      ->check([](const std::string& v) {
        transport::DiscoveryServerAddress a;
        std::string why;
        return transport::parse_discovery_server(v, a, &why) ? std::string() : why;
      });
  app.add_option("--script", o.script, "A script to run (YAML timeline; docs/client-scripts.md)")->check(CLI::ExistingFile);
  app.add_flag("--follow", o.follow, "Print the live state, one line per second");
  app.add_option("--frames", o.frames_out, "Write every whole frame received to this CSV file");
  app.add_flag("--reliable", o.reliable, "Read the reliable frame topic (every tick; for recorders)");
  app.add_option("--timeout", o.timeout, "Give up after this many s (exit status 1)")->check(CLI::Range(0.1, 86400.0));
  app.add_option("--join-timeout", o.join_timeout, "Give up joining after this many s")->check(CLI::Range(0.1, 3600.0));
  return app::cli_main(app, argc, argv, [&] { return run(o); });
}
