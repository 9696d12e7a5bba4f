// velos-gateway: a live session in a web browser. A DDS participant of the session on one side,
// an HTTP + WebSocket server for the page (client/web/) on the other (docs/web-client.md).
#include <atomic>
#include <csignal>
#include <cstdio>

#include "idl/transport/TransportOption.hpp"
#include "common/app/CliMain.hpp"
#include "idl/transport/Invitation.hpp"
#include "idl/transport/Names.hpp"
#include "idl/transport/Participant.hpp"
#include "server/gateway/Gateway.hpp"

using namespace velos;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

struct Options {
  std::uint32_t domain{0};
  std::string transport{"shm"};
  std::string partition;
  std::string discovery_server;
  std::string listen{"127.0.0.1:8080"};
  std::string tls_cert, tls_key;
  std::string invites;
  bool open{false};
  std::string web_root{VELOS_WEB_ROOT};
  std::string scene;
  std::string recording;
  double wait{60.0};
  bool print_links{false};
  std::string secure;
};

bool split_listen(const std::string& text, std::string& address, std::uint16_t& port) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) return false;
  address = text.substr(0, colon);
  const std::string p = text.substr(colon + 1);
  if (p.empty() || p.size() > 5 || p.find_first_not_of("0123456789") != std::string::npos) return false;
  const unsigned long v = std::stoul(p);
  if (v > 65535) return false;
  port = static_cast<std::uint16_t>(v);
  return true;
}

int serve(const Options& o) {
  gateway::GatewayOptions g;
  g.session.domain = o.domain;
  g.session.name = "velos-gateway";
  transport::parse_transport(o.transport, g.session.transport);
  g.session.partition = o.partition;
  g.session.discovery_server = o.discovery_server;
  split_listen(o.listen, g.web.address, g.web.port);
  g.web.tls_cert = o.tls_cert;
  g.web.tls_key = o.tls_key;
  if (!o.secure.empty()) {
    if (!transport::is_session_folder(o.secure))
      throw scene::InputError(o.secure, 0, 0, "not a session folder", "the folder of tools/velos-invite init DIR");
    g.session.security = transport::load_invitation(o.secure, "gateway").files;
    g.secure = o.secure;
  }
  const std::string invites_file = o.invites.empty() && !o.secure.empty() ? o.secure + "/web-invites.yaml" : o.invites;
  g.invites = o.open ? gateway::Invites::open_to_observers() : gateway::Invites::load(invites_file);
  g.web_root = o.web_root;
  if (!o.scene.empty()) g.scene = o.scene;
  if (!o.recording.empty()) g.recording = o.recording;
  g.wait_session = std::chrono::milliseconds(static_cast<long long>(o.wait * 1000));
  if (!std::filesystem::exists(g.web_root / "index.html"))
    std::fprintf(stderr, "velos-gateway: warning: no page in %s (build the target velos_web, or give --web-root)\n",
                 g.web_root.c_str());

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (o.recording.empty())
    std::fprintf(stderr, "velos-gateway: waiting for the session on domain %u (%s)\n", o.domain, o.transport.c_str());
  else
    std::fprintf(stderr, "velos-gateway: replaying %s\n", o.recording.c_str());
  const gateway::Invites invites = g.invites;
  gateway::Gateway gw(std::move(g));
  std::fprintf(stderr, "velos-gateway: listening on %s\n", gw.url().c_str());
  if (o.print_links)
    for (const auto& inv : invites.list())
      std::fprintf(stderr, "velos-gateway:   %s (%s): %s/?token=%s\n", inv.name.c_str(), transport::role_name(inv.role),
                   gw.url().c_str(), inv.token.c_str());
  std::fflush(stderr);
  gw.run(g_stop);
  std::fprintf(stderr, "velos-gateway: stopped\n");
  return app::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"velos-gateway: a live VELOS session in a web browser. Joins the session on its DDS domain and serves the\n"
               "page (client/web) over HTTP and WebSocket: every browser sees the session and, with an invitation\n"
               "token, takes part as that person (designer, crew, passenger or observer). docs/web-client.md.",
               "velos-gateway"};
  Options o;
  app.add_option("--domain", o.domain, "DDS domain id of the session (0..232)")->check(CLI::Range(0, 232));
  app.add_option("--transport", o.transport, transport::kTransportOptionHelp)
      ->check(CLI::IsMember({"shm", "udp-localhost"}));
  auto* partition = app.add_option("--partition", o.partition, "The session's DDS partition, if it has one");
  app.add_option("--discovery-server", o.discovery_server, "Discover through a Fast DDS Discovery Server at HOST:PORT")
      ->check([](const std::string& v) {
        transport::DiscoveryServerAddress a;
        std::string why;
        return transport::parse_discovery_server(v, a, &why) ? std::string() : why;
      })
      ->excludes(partition);
  app.add_option("--listen", o.listen,
                 "ADDRESS:PORT to serve the page on (default 127.0.0.1:8080, this host only; port 0: any free port, "
                 "printed). Behind a reverse proxy: docs/web-client.md")
      ->check([](const std::string& v) {
        std::string a;
        std::uint16_t p;
        return split_listen(v, a, p) ? std::string() : "expected ADDRESS:PORT, e.g. 127.0.0.1:8080";
      });
  auto* cert = app.add_option("--tls-cert", o.tls_cert, "Serve HTTPS and WSS with this certificate chain (PEM)")->check(CLI::ExistingFile);
  auto* key = app.add_option("--tls-key", o.tls_key, "... and this private key (PEM)")->check(CLI::ExistingFile);
  cert->needs(key);
  key->needs(cert);
  auto* invites = app.add_option("--invites", o.invites, "Who may join: a YAML file of tokens with names and roles "
                                                          "(docs/web-protocol.md)")
                      ->check(CLI::ExistingFile);
  auto* open = app.add_flag("--open", o.open, "No invitations: anybody who reaches the page may watch (as an observer), nobody may act");
  invites->excludes(open);
  app.add_option("--web-root", o.web_root, "Folder of the bundled page (default: the build tree's client/web/dist)");
  app.add_option("--scene", o.scene, "The session's scene file, if its own path (SessionInfo.scene_file) is not on this host");
  app.add_option("--recording", o.recording,
                 "Serve this session recording (velos-server --record) instead of a live session: each browser replays it "
                 "with a timeline; no DDS")
      ->check(CLI::ExistingFile);
  app.add_option("--secure", o.secure,
                 "The session is secure (DDS Security): its folder of tools/velos-invite. Each browser joins with its "
                 "person's invitation; the tokens are DIR/web-invites.yaml unless --invites says otherwise")
      ->check(CLI::ExistingDirectory);
  app.add_flag("--print-links", o.print_links, "Print each invited person's link (with their token) once listening");
  app.add_option("--wait", o.wait, "Give up if no session answers within this many s (default 60)")->check(CLI::Range(0.1, 86400.0));
  return app::cli_main(app, argc, argv, [&] {
    if (o.invites.empty() && !o.open && o.secure.empty()) {
      std::fprintf(stderr, "velos-gateway: give --invites FILE (who may join), or --open (anybody may watch)\n"
                           "Run with --help for usage.\n");
      return app::kExitBadInput;
    }
    return serve(o);
  });
}
