// velos-capture: pictures and videos of a run, a session recording or a live session, rendered
// off-screen through OSMesa (docs/capture.md).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <unistd.h>

#include "idl/transport/TransportOption.hpp"
#include "client/capture/LiveTimeline.hpp"
#include "common/app/CliMain.hpp"
#include "idl/transport/Invitation.hpp"
#include "idl/transport/Participant.hpp"
#include "render/gl/Renderer.hpp"
#include "render/output/VideoWriter.hpp"
#include "render/scene/DeckModel.hpp"
#include "render/timeline/Capture.hpp"
#include "render/timeline/SourceFiles.hpp"

using namespace velos;
namespace fs = std::filesystem;

namespace {

struct Options {
  std::string source;
  std::string out;
  int width{1280}, height{720};
  double fps{25.0}, speed{1.0};
  std::string camera{"overview"};
  std::optional<double> from, to;
  std::string format;
  std::string scene;
  int domain{-1};
  std::string partition, transport{"shm"}, discovery_server;
  std::string name{"capture"};
  std::string secure;
  double join_timeout{20.0};
  double idle_timeout{30.0};
  bool quiet{false};
};

struct Progress {
  bool terminal{isatty(STDERR_FILENO) == 1};
  bool quiet{false};
  std::chrono::steady_clock::time_point start{std::chrono::steady_clock::now()}, last{};
  void operator()(std::uint64_t done, std::uint64_t total, double t) {
    if (quiet || !terminal) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::milliseconds(200) && done != total) return;
    last = now;
    const double wall = std::chrono::duration<double>(now - start).count();
    if (total) std::fprintf(stderr, "\rvelos-capture: frame %llu/%llu  t %.1f s  %.1f frames/s ", static_cast<unsigned long long>(done),
                            static_cast<unsigned long long>(total), t, wall > 0 ? static_cast<double>(done) / wall : 0.0);
    else std::fprintf(stderr, "\rvelos-capture: frame %llu  t %.1f s (live)  %.1f frames/s ", static_cast<unsigned long long>(done), t,
                      wall > 0 ? static_cast<double>(done) / wall : 0.0);
  }
  void end() const {
    if (!quiet && terminal) std::fputc('\n', stderr);
  }
};

int run(const Options& o) {
  const bool live = o.domain >= 0;
  if (live == !o.source.empty()) {
    std::fprintf(stderr, "velos-capture: give a SOURCE file or --domain D (a live session), not %s\n", live ? "both" : "neither");
    return app::kExitBadInput;
  }
  std::string format = o.format;
  if (format.empty()) format = fs::path(o.out).extension() == ".mp4" ? "mp4" : "png";
  if (format == "mp4" && (o.width % 2 || o.height % 2)) {
    std::fprintf(stderr, "velos-capture: an MP4 needs an even --width and --height (yuv420p), not %dx%d\n", o.width, o.height);
    return app::kExitBadInput;
  }
  for (const auto& [what, v] : {std::pair{"--from", o.from}, std::pair{"--to", o.to}})
    if (v && !(std::abs(*v) <= 1e7)) {
      std::fprintf(stderr, "velos-capture: %s %g is not a sim time (s, at most 1e7)\n", what, *v);
      return app::kExitBadInput;
    }
  if (o.from && o.to && *o.to < *o.from) {
    std::fprintf(stderr, "velos-capture: --to %.3f is before --from %.3f\n", *o.to, *o.from);
    return app::kExitBadInput;
  }
  const std::optional<fs::path> scene_override = o.scene.empty() ? std::nullopt : std::optional<fs::path>(o.scene);

  std::optional<render::LoadedSource> file;
  std::unique_ptr<transport::Participant> participant;
  std::unique_ptr<client::LiveTimeline> session;
  if (live) {
    transport::ParticipantOptions po;
    po.domain = static_cast<std::uint32_t>(o.domain);
    po.name = o.name;
    transport::parse_transport(o.transport, po.transport);
    po.partition = o.partition;
    po.discovery_server = o.discovery_server;
    if (!o.secure.empty()) {
      const transport::Invitation inv = transport::load_invitation(o.secure);
      if (inv.role != "observer")
        throw scene::InputError(o.secure, 0, 0, "the invitation of a " + inv.role + "; a capture joins as an observer",
                                "an observer's invitation folder (velos-invite add DIR NAME observer)");
      po.security = inv.files;
    }
    participant = std::make_unique<transport::Participant>(po);
    session = std::make_unique<client::LiveTimeline>(*participant, o.name, std::chrono::milliseconds(static_cast<long>(o.join_timeout * 1000)),
                                                      scene_override);
  } else {
    try {
      file = render::load_source(o.source, scene_override);
    } catch (const scene::InputError&) {
      throw;
    } catch (const std::exception& e) {  // a damaged or foreign file
      std::fprintf(stderr, "velos-capture: error: %s\n", e.what());
      return app::kExitBadInput;
    }
  }
  const scene::Scene& sc = live ? session->scene() : file->scene;
  const render::StateSource states =
      live ? render::StateSource{[&](double t) { return session->at(t); }, [&] { return session->begin(); }, [&] { return session->end(); }}
           : render::states_of(*file->timeline);

  render::Camera camera = [&] {
    try {
      return render::Camera(o.camera, sc);
    } catch (const std::invalid_argument& e) {
      throw scene::InputError("--camera", 0, 0, e.what(), "a camera of docs/capture.md");
    }
  }();
  render::FramePlan plan;
  plan.fps = o.fps;
  plan.speed = o.speed;
  plan.from = o.from;
  plan.to = o.to;
  if (!live) {  // before anything is written: a span with no frame leaves --out as it was
    std::uint64_t planned = 0;
    try {
      planned = render::frame_count(plan, plan.from.value_or(states.begin()), plan.to.value_or(states.end()));
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "velos-capture: %s\n", e.what());
      return app::kExitBadInput;
    }
    if (planned == 0) {
      std::fprintf(stderr, "velos-capture: no frame in the requested span (the source covers %.2f..%.2f s)\n", states.begin(), states.end());
      return app::kExitBadInput;
    }
  }
  const render::DeckModel model = render::build_deck_model(sc);
  render::Renderer renderer(model, o.width, o.height);
  std::unique_ptr<render::FrameSink> sink = format == "mp4" ? render::open_mp4(o.out, o.width, o.height, o.fps) : render::open_png_sequence(o.out);

  Progress progress;
  progress.quiet = o.quiet;
  render::CaptureHooks hooks;
  hooks.progress = [&](std::uint64_t d, std::uint64_t n, double t) { progress(d, n, t); };
  if (live) {
    const auto idle = std::chrono::milliseconds(static_cast<long>(o.idle_timeout * 1000));
    hooks.wait_for = [&session, idle](double t) { return session->wait_for(t, idle); };
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint64_t frames = render::capture(renderer, model, states, camera, plan, *sink, hooks);
  sink->close();
  progress.end();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (frames == 0) {
    std::fprintf(stderr, "velos-capture: no frame in the requested span (the source covers %.2f..%.2f s)\n", states.begin(), states.end());
    return app::kExitBadInput;
  }
  std::printf("velos-capture: wrote %s (%s, %dx%d, %llu frames at %g fps, sim %.2f..%.2f s, camera %s) in %.1f s, %.1f frames/s; %s\n",
              o.out.c_str(), format == "mp4" ? "H.264 MP4" : "PNG frames", o.width, o.height, static_cast<unsigned long long>(frames),
              o.fps, plan.from.value_or(states.begin()), render::frame_time(plan, plan.from.value_or(states.begin()), frames - 1),
              o.camera.c_str(), wall, static_cast<double>(frames) / std::max(wall, 1e-9), renderer.context().renderer().c_str());
  return app::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"velos-capture: renders a VELOS run (velos-sim run DIR/trajectories.sqlite), a session recording "
               "(velos-server --record FILE) or a live session (--domain D, joining as an observer) off-screen "
               "through OSMesa, into an H.264 MP4 or numbered PNG frames. Frames are at fixed steps of sim time, "
               "interpolated between the source's samples. See docs/capture.md.",
               "velos-capture"};
  Options o;
  app.add_option("source", o.source, "A run's trajectories.sqlite or a session recording (omit with --domain)");
  app.add_option("--out", o.out, "The video (.mp4) or a folder for PNG frames")->required();
  app.add_option("--width", o.width, "Frame width in pixels (default 1280)")->check(CLI::Range(16, 8192));
  app.add_option("--height", o.height, "Frame height in pixels (default 720)")->check(CLI::Range(16, 8192));
  app.add_option("--fps", o.fps, "Video frames per second; frames are 1/fps of sim time apart at --speed 1 (default 25)")
      ->check(CLI::Range(0.01, 240.0));
  app.add_option("--speed", o.speed, "Sim seconds per video second: 2 makes a video twice as fast as real time (default 1)")
      ->check(CLI::Range(0.01, 1000.0));
  app.add_option("--camera", o.camera,
                 "overview (default), top or top:DECK (plan), ship (fixed to the ship, from aft), follow:NAME (at the eyes "
                 "of an avatar, by participant name, or of an agent, by id), or a camera of the scene's cameras:");
  app.add_option("--from", o.from, "Start at this sim time, s (default: the source's first sample)");
  app.add_option("--to", o.to, "End at this sim time, s (default: the source's last sample, or when the live session ends)");
  app.add_option("--format", o.format, "mp4 or png (default: mp4 if --out ends in .mp4, else png)")->check(CLI::IsMember({"mp4", "png"}));
  app.add_option("--scene", o.scene, "Draw this scene (file or folder) instead of the one the source names");
  app.add_option("--domain", o.domain, "Capture the live session on this DDS domain (0..232)")->check(CLI::Range(0, 232));
  app.add_option("--partition", o.partition, "The live session's DDS partition");
  app.add_option("--transport", o.transport, transport::kTransportOptionHelp)->check(CLI::IsMember({"shm", "udp-localhost"}));
  app.add_option("--discovery-server", o.discovery_server, "Discover the live session through a Discovery Server at HOST:PORT");
  app.add_option("--name", o.name, "Observer name in the live session (default capture)");
  app.add_option("--secure", o.secure, "Capture a secure session (DDS Security) with an observer's invitation folder "
                                       "(velos-invite add DIR NAME observer; docs/security.md)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--join-timeout", o.join_timeout, "Give up joining a live session after this many s (default 20)")->check(CLI::Range(0.1, 3600.0));
  app.add_option("--idle-timeout", o.idle_timeout, "End a live capture when nothing arrived for this many s (default 30)")
      ->check(CLI::Range(0.1, 86400.0));
  app.add_flag("--quiet", o.quiet, "No progress line");
  return app::cli_main(app, argc, argv, [&] { return run(o); });
}
