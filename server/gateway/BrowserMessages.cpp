#include "server/gateway/BrowserMessages.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include "idl/transport/Names.hpp"
#include "server/gateway/BrowserCommand.hpp"

namespace velos::gateway {

namespace {

using nlohmann::json;

template <typename T>
void put(std::string& out, std::size_t at, T v) {
  std::memcpy(out.data() + at, &v, sizeof v);  // x86-64 and every browser's DataView: little-endian
}

std::int16_t quantise(float v, float origin, float quantum) {
  const float q = std::round((v - origin) / quantum);
  return static_cast<std::int16_t>(std::clamp(q, -32767.0f, 32767.0f));
}

std::uint8_t heading_of(float vx, float vy) {
  if (vx * vx + vy * vy < 1e-6f) return 0;
  const double a = std::atan2(vy, vx);  // -pi..pi
  const double turns = a / (2 * M_PI) + (a < 0 ? 1.0 : 0.0);
  return static_cast<std::uint8_t>(static_cast<int>(std::lround(turns * 256.0)) & 0xff);
}

std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

}  // namespace

std::string encode_frame(const client::WholeFrame& f, const Quantiser& q, const std::map<std::uint16_t, std::uint8_t>& deck_index) {
  std::string out(kFrameHeaderBytes + kFrameAgentBytes * f.agents.size(), '\0');
  put<std::uint32_t>(out, 0, kFrameMagic);
  put<std::uint32_t>(out, 4, static_cast<std::uint32_t>(f.agents.size()));
  put<double>(out, 8, static_cast<double>(f.tick));
  put<double>(out, 16, f.sim_time);
  put<double>(out, 24, static_cast<double>(f.stamp_ns) * 1e-6);
  put<float>(out, 32, q.origin_x);
  put<float>(out, 36, q.origin_y);
  put<float>(out, 40, q.quantum);
  std::size_t at = kFrameHeaderBytes;
  for (const AgentState& a : f.agents) {
    const auto deck = deck_index.find(a.deck());
    put<std::uint32_t>(out, at, a.id());
    put<std::int16_t>(out, at + 4, quantise(a.x(), q.origin_x, q.quantum));
    put<std::int16_t>(out, at + 6, quantise(a.y(), q.origin_y, q.quantum));
    put<std::uint8_t>(out, at + 8, deck == deck_index.end() ? std::uint8_t{255} : deck->second);
    put<std::uint8_t>(out, at + 9, a.status());
    put<std::uint8_t>(out, at + 10, a.flags());
    put<std::uint8_t>(out, at + 11, heading_of(a.vx(), a.vy()));
    at += kFrameAgentBytes;
  }
  return out;
}

std::string session_message(const SessionInfo& s) {
  json participants = json::array();
  for (const auto& p : s.participants())
    participants.push_back({{"id", p.id()}, {"name", p.name()}, {"role", transport::role_name(p.role())}, {"avatar", p.avatar()}});
  return dump({{"type", "session"}, {"scene", s.scene()}, {"case", s.scene_case()}, {"seed", s.seed()}, {"dt", s.dt()},
               {"tick", s.tick()}, {"sim_time", s.sim_time()}, {"status", transport::session_status_name(s.status())}, {"agents", s.agents()},
               {"arrived", s.arrived()}, {"speed", s.speed()}, {"hs", s.hs()}, {"tp", s.tp()}, {"heading", s.heading()},
               {"participants", participants}});
}

std::string ship_message(const ShipState& s) {
  return dump({{"type", "ship"}, {"tick", s.tick()}, {"sim_time", s.sim_time()},
               {"translation", {s.translation()[0], s.translation()[1], s.translation()[2]}},
               {"rotation", {s.rotation()[0], s.rotation()[1], s.rotation()[2]}}});
}

std::string event_message(const Event& e) {
  return dump({{"type", "event"}, {"seq", e.seq()}, {"tick", e.tick()}, {"sim_time", e.sim_time()},
               {"kind", transport::event_kind_name(e.kind())}, {"agent", e.agent()}, {"participant", e.participant()},
               {"client", e.client()}, {"subject", e.subject()}, {"detail", e.detail()}});
}

std::string groups_message(std::uint64_t seed, const std::vector<std::uint16_t>& of_agent) {
  return dump({{"type", "groups"}, {"seed", seed}, {"of_agent", of_agent}});
}

std::string welcome_message(const std::string& name, Role role, double replay_duration) {
  const bool replay = replay_duration >= 0;
  json j{{"type", "welcome"}, {"name", name}, {"role", transport::role_name(role)}, {"may", commands_of(role, replay)},
         {"replay", replay}};
  if (replay) j["duration"] = replay_duration;
  return dump(j);
}

std::string replay_seek_message(double t) { return dump({{"type", "replay_seek"}, {"t", t}}); }

std::string joined_message(std::uint32_t participant, std::int32_t avatar) {
  return dump({{"type", "joined"}, {"participant", participant}, {"avatar", avatar}});
}

std::string join_failed_message(const std::string& why) { return dump({{"type", "join_failed"}, {"why", why}}); }

std::string refused_message(const std::string& request, const std::string& why) {
  return dump({{"type", "refused"}, {"request", request}, {"why", why}});
}

std::string pong_message(double t, std::uint64_t tick) { return dump({{"type", "pong"}, {"t", t}, {"tick", tick}}); }

}  // namespace velos::gateway
