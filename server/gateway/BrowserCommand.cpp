#include "server/gateway/BrowserCommand.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <nlohmann/json.hpp>

namespace velos::gateway {

namespace {

using nlohmann::json;

struct Malformed {
  std::string why;
};

/// A numeric field: absent -> `fallback` (or Malformed if required), not a finite number within
/// [lo, hi] -> Malformed.
double number(const json& j, const char* key, double lo, double hi, std::optional<double> fallback = std::nullopt) {
  const auto it = j.find(key);
  if (it == j.end()) {
    if (fallback) return *fallback;
    throw Malformed{std::string("'") + key + "' is missing"};
  }
  if (!it->is_number()) throw Malformed{std::string("'") + key + "' is not a number"};
  const double v = it->get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) throw Malformed{std::string("'") + key + "' is out of range"};
  return v;
}

std::string text(const json& j, const char* key, bool required) {
  const auto it = j.find(key);
  if (it == j.end()) {
    if (!required) return {};
    throw Malformed{std::string("'") + key + "' is missing"};
  }
  if (!it->is_string()) throw Malformed{std::string("'") + key + "' is not a string"};
  std::string s = it->get<std::string>();
  if (s.size() > 128) throw Malformed{std::string("'") + key + "' is longer than 128 characters"};
  return s;
}

constexpr double kMaxSpeed = 20.0;        // m/s: far above any walker; the server caps the real speed
constexpr double kMaxCoordinate = 1.0e4;  // m: a ship is smaller

template <typename Kind, std::size_t N>
Kind named(const std::pair<const char*, Kind> (&table)[N], const std::string& name, const char* what) {
  for (const auto& [n, k] : table)
    if (name == n) return k;
  throw Malformed{std::string("unknown ") + what + " '" + name.substr(0, 32) + "'"};
}

constexpr std::pair<const char*, CrewActionKind> kCrewActions[] = {
    {"open_door", CrewActionKind::CREW_OPEN_DOOR},     {"close_door", CrewActionKind::CREW_CLOSE_DOOR},
    {"block_area", CrewActionKind::CREW_BLOCK_AREA},   {"unblock_area", CrewActionKind::CREW_UNBLOCK_AREA},
    {"guide_group", CrewActionKind::CREW_GUIDE_GROUP}, {"sound_alarm", CrewActionKind::CREW_SOUND_ALARM}};

constexpr std::pair<const char*, ControlKind> kControls[] = {
    {"start", ControlKind::CONTROL_START}, {"pause", ControlKind::CONTROL_PAUSE},
    {"resume", ControlKind::CONTROL_RESUME}, {"step", ControlKind::CONTROL_STEP},
    {"speed", ControlKind::CONTROL_SPEED}, {"stop", ControlKind::CONTROL_STOP},
    {"reset", ControlKind::CONTROL_RESET}, {"sea_state", ControlKind::CONTROL_SEA_STATE},
    {"heading", ControlKind::CONTROL_HEADING}};

BrowserCommand crew(const json& j) {
  CrewCommand c;
  c.kind = named(kCrewActions, text(j, "action", true), "crew action");
  c.name = text(j, "name", false);
  c.x0 = number(j, "x0", -kMaxCoordinate, kMaxCoordinate, 0.0);
  c.y0 = number(j, "y0", -kMaxCoordinate, kMaxCoordinate, 0.0);
  c.x1 = number(j, "x1", -kMaxCoordinate, kMaxCoordinate, 0.0);
  c.y1 = number(j, "y1", -kMaxCoordinate, kMaxCoordinate, 0.0);
  c.deck = static_cast<std::int32_t>(number(j, "deck", -1, 65535, -1.0));
  return c;
}

BrowserCommand control(const json& j) {
  ControlCommand c;
  c.kind = named(kControls, text(j, "kind", true), "control");
  switch (c.kind) {
    case ControlKind::CONTROL_STEP: c.count = static_cast<std::uint64_t>(number(j, "count", 1, 1e6, 1.0)); break;
    case ControlKind::CONTROL_RESET: c.count = static_cast<std::uint64_t>(number(j, "count", 0, 9.0e15)); break;
    case ControlKind::CONTROL_SPEED: c.a = number(j, "factor", 0.01, 1000.0); break;
    case ControlKind::CONTROL_SEA_STATE:
      c.a = number(j, "hs", 0.0, 30.0);
      c.b = number(j, "tp", 0.0, 60.0);
      break;
    case ControlKind::CONTROL_HEADING: c.a = number(j, "heading", -100.0, 100.0); break;
    default: break;
  }
  return c;
}

constexpr std::pair<const char*, ReplayCommand::Action> kReplayActions[] = {
    {"play", ReplayCommand::Action::Play}, {"pause", ReplayCommand::Action::Pause}, {"seek", ReplayCommand::Action::Seek}};

BrowserCommand replay(const json& j) {
  ReplayCommand c;
  c.action = named(kReplayActions, text(j, "action", true), "replay action");
  c.t = number(j, "t", -1.0, 1e7, -1.0);
  c.speed = number(j, "speed", 0.0, 100.0, 0.0);
  return c;
}

constexpr std::pair<const char*, HazardState> kHazardStates[] = {
    {"passable", HazardState::HAZARD_PASSABLE}, {"slowed", HazardState::HAZARD_SLOWED}, {"impassable", HazardState::HAZARD_IMPASSABLE}};

// Only what the wire cannot carry is refused here; whether the zone exists and the values suit its
// state is the server's check (HazardPlayer::check), whose reason the page is told as a notice.
BrowserCommand hazard(const json& j) {
  HazardCommand c;
  c.zone = text(j, "zone", true);
  c.state = named(kHazardStates, text(j, "state", true), "hazard state");
  c.speed_factor = number(j, "speed_factor", 0.0, 1.0, 1.0);
  c.visibility_m = number(j, "visibility_m", 0.0, 1.0e4, 0.0);
  c.water_depth_m = number(j, "water_depth_m", 0.0, 100.0, 0.0);
  return c;
}

BrowserCommand decode(const json& j) {
  if (!j.is_object()) throw Malformed{"not a JSON object"};
  const std::string type = text(j, "type", true);
  if (type == "move") return MoveCommand{number(j, "vx", -kMaxSpeed, kMaxSpeed), number(j, "vy", -kMaxSpeed, kMaxSpeed)};
  if (type == "go") return GoCommand{number(j, "x", -kMaxCoordinate, kMaxCoordinate), number(j, "y", -kMaxCoordinate, kMaxCoordinate)};
  if (type == "crew") return crew(j);
  if (type == "control") return control(j);
  if (type == "ping") return PingCommand{number(j, "t", -1e300, 1e300, 0.0)};
  if (type == "replay") return replay(j);
  if (type == "hazard") return hazard(j);
  throw Malformed{"unknown type '" + type.substr(0, 32) + "'"};
}

}  // namespace

const char* command_type(const BrowserCommand& c) {
  static constexpr const char* kNames[] = {"move", "go", "crew", "control", "ping", "replay", "hazard"};
  return kNames[c.index()];
}

DecodedCommand decode_command(std::string_view text) {
  DecodedCommand out;
  const json j = json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded()) {
    out.error = "malformed: not JSON";
    return out;
  }
  try {
    out.command = decode(j);
    out.ok = true;
  } catch (const Malformed& m) {
    out.error = ("malformed: " + m.why).substr(0, 120);
  }
  return out;
}

std::vector<std::string> commands_of(Role role, bool replay) {
  if (replay) return {"replay", "ping"};
  switch (role) {
    case Role::ROLE_DESIGNER: return {"move", "go", "crew", "control", "hazard", "ping"};
    case Role::ROLE_CREW: return {"move", "go", "crew", "ping"};
    case Role::ROLE_PASSENGER: return {"move", "go", "ping"};
    case Role::ROLE_OBSERVER: break;
  }
  return {"ping"};
}

bool role_may(Role role, const BrowserCommand& c, bool replay) {
  const auto may = commands_of(role, replay);
  return std::find(may.begin(), may.end(), command_type(c)) != may.end();
}

}  // namespace velos::gateway
