// velos-fuzz-recording-seed FILE: a small real session recording for the recording fuzzer's
// corpus (and, by its inputs' CDR, the server-input fuzzer's): the shipped session scene, a
// designer and a crew member joined, their avatars moved, a door opened, a group guided, an area
// blocked, a pause, a step, a resume, a speed and a leave, over six ticks; every frame, ship
// state, input and event as velos-server records them.
#include <cstdio>
#include <vector>

#include "common/scene/SceneLoader.hpp"
#include "server/dds/WireConvert.hpp"
#include "server/recorder/SessionRecording.hpp"
#include "server/session/RecordedRun.hpp"
#include "server/session/SessionHost.hpp"

using namespace velos;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: velos-fuzz-recording-seed FILE\n");
    return 2;
  }
  const auto scene = scene::load_scene(VELOS_SOURCE_DIR "/scenes/ropax-deck5-session");
  server::HostOptions options;
  options.speed = 0.0;
  server::SessionHost host(scene, options);
  auto meta = server::recording_meta(scene, options);
  meta["publish_every"] = "1";
  server::SessionWriter rec(argv[1], meta);

  auto apply = [&](const server::Input& in) {
    rec.input(host.resets(), host.sim().tick(), in);
    host.apply(in);
  };
  auto record_frame = [&] {
    std::vector<AgentFrame> chunks;
    server::to_wire(host.sim(), 0, chunks);
    rec.frame(host.resets(), chunks);
    ShipState ship;
    server::to_wire(host.sim(), ship);
    rec.ship(host.resets(), ship, host.session_info());
  };

  Join designer;
  designer.client("designer");
  designer.name("ana");
  designer.role(Role::ROLE_DESIGNER);
  Join crew = designer;
  crew.client("crew");
  crew.name("kostas");
  crew.role(Role::ROLE_CREW);
  record_frame();
  apply(designer);
  apply(crew);
  for (int tick = 0; tick < 6; ++tick) {
    if (tick == 1) {
      AvatarInput walk;
      walk.participant(1);
      walk.seq(1);
      walk.avatar(16);
      walk.mode(AvatarMode::AVATAR_VELOCITY);
      walk.x(0.5);
      apply(walk);
      AvatarInput go = walk;
      go.participant(2);
      go.avatar(17);
      go.mode(AvatarMode::AVATAR_TARGET);
      go.x(4.0);
      go.y(0.0);
      apply(go);
    }
    if (tick == 2) {
      CrewAction open;
      open.participant(2);
      open.seq(1);
      open.kind(CrewActionKind::CREW_OPEN_DOOR);
      open.name("D3");
      open.deck(-1);
      apply(open);
      CrewAction guide = open;
      guide.seq(2);
      guide.kind(CrewActionKind::CREW_GUIDE_GROUP);
      guide.name("group-A");
      guide.x0(4.0);
      apply(guide);
      CrewAction block = open;
      block.seq(3);
      block.kind(CrewActionKind::CREW_BLOCK_AREA);
      block.name("");
      block.x0(-12.0);
      block.y0(-1.0);
      block.x1(-11.0);
      block.y1(1.0);
      apply(block);
    }
    if (tick == 4) {
      SessionControl pause;
      pause.participant(1);
      pause.seq(1);
      pause.kind(ControlKind::CONTROL_PAUSE);
      apply(pause);
      SessionControl step = pause;
      step.seq(2);
      step.kind(ControlKind::CONTROL_STEP);
      step.count(1);
      apply(step);
    }
    if (tick == 5) {
      SessionControl resume;
      resume.participant(1);
      resume.seq(3);
      resume.kind(ControlKind::CONTROL_RESUME);
      apply(resume);
      SessionControl speed = resume;
      speed.seq(4);
      speed.kind(ControlKind::CONTROL_SPEED);
      speed.a(2.0);
      apply(speed);
      Leave leave;
      leave.client("crew");
      leave.participant(2);
      apply(leave);
    }
    const bool stepped = host.step();
    rec.events(host.take_events());
    if (stepped) record_frame();
  }
  rec.close();
  return 0;
}
