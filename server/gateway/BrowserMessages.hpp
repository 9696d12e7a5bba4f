#pragma once
/// What the gateway sends a browser (docs/web-protocol.md, "Server to browser"): the session's
/// state as JSON text, and agent frames as compact binary, each encoded once for every browser.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <velos.h>

#include "client/session/FrameAssembler.hpp"

namespace velos::gateway {

/// How positions are quantised in a binary frame: x = origin + q * quantum, q a 16-bit integer.
struct Quantiser {
  float origin_x{0}, origin_y{0};  ///< m: the middle of the decks
  float quantum{0.01f};            ///< m
};

inline constexpr std::uint32_t kFrameMagic = 0x31524656;  // "VFR1"
inline constexpr std::size_t kFrameHeaderBytes = 48;
inline constexpr std::size_t kFrameAgentBytes = 12;

/// A whole tick as one binary message. `deck_index` maps deck ids to their index in the scene's
/// decks (unknown decks: 255).
std::string encode_frame(const client::WholeFrame& frame, const Quantiser& q,
                         const std::map<std::uint16_t, std::uint8_t>& deck_index);

std::string session_message(const SessionInfo& info);
std::string ship_message(const ShipState& ship);
std::string event_message(const Event& event);
std::string groups_message(std::uint64_t seed, const std::vector<std::uint16_t>& of_agent);
/// `replay_duration` < 0: a live session; else a recording of that many s.
std::string welcome_message(const std::string& name, Role role, double replay_duration);
/// In a replay: this browser's cursor moved back, or jumped; what it saw is to be forgotten.
std::string replay_seek_message(double t);
std::string joined_message(std::uint32_t participant, std::int32_t avatar);
std::string join_failed_message(const std::string& why);
std::string refused_message(const std::string& request, const std::string& why);
std::string pong_message(double t, std::uint64_t tick);

}  // namespace velos::gateway
