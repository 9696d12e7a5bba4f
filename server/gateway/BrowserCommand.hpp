#pragma once
/// What a browser asks for (docs/web-protocol.md, "Browser to server"), decoded and checked: a
/// message either becomes one well-formed command or is refused with the reason the page is told.
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <velos.h>

namespace velos::gateway {

struct MoveCommand {
  double vx{0}, vy{0};  ///< m/s, ship frame
};
struct GoCommand {
  double x{0}, y{0};  ///< m, ship frame
};
struct CrewCommand {
  CrewActionKind kind{CrewActionKind::CREW_SOUND_ALARM};
  std::string name;
  double x0{0}, y0{0}, x1{0}, y1{0};  ///< m
  std::int32_t deck{-1};
};
struct ControlCommand {
  ControlKind kind{ControlKind::CONTROL_PAUSE};
  std::uint64_t count{0};
  double a{0}, b{0};  ///< as SessionControl.a and .b
};
struct PingCommand {
  double t{0};
};
/// Only where the gateway serves a recording: where this browser is on its timeline.
struct ReplayCommand {
  enum class Action { Play, Pause, Seek } action{Action::Play};
  double t{-1};       ///< s on the timeline; < 0: where it is
  double speed{0};    ///< > 0: play at this speed
};

/// A hazard zone's state (designers; docs/hazards.md): the server checks it as a time table's row.
struct HazardCommand {
  std::string zone;
  HazardState state{HazardState::HAZARD_PASSABLE};
  double speed_factor{1.0};
  double visibility_m{0.0};   ///< 0: clear air
  double water_depth_m{0.0};  ///< 0: dry
};

using BrowserCommand = std::variant<MoveCommand, GoCommand, CrewCommand, ControlCommand, PingCommand, ReplayCommand, HazardCommand>;

/// The message's `type` as the protocol names it: "move", "go", "crew", "control", "ping", "replay",
/// "hazard".
const char* command_type(const BrowserCommand& c);

struct DecodedCommand {
  bool ok{false};
  BrowserCommand command;
  std::string error;  ///< when not ok: "malformed: ..." (the close reason; at most 120 bytes)
};

/// Decodes one text message. Every number must be finite and within what the wire can carry.
DecodedCommand decode_command(std::string_view text);

/// The message types `role` may send (the page shows its controls from it): in a live session by
/// role; in a replay, only "replay" and "ping", for everyone.
std::vector<std::string> commands_of(Role role, bool replay = false);
bool role_may(Role role, const BrowserCommand& c, bool replay = false);

}  // namespace velos::gateway
