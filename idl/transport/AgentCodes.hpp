#pragma once
/// The codes in AgentState.status and AgentState.flags (idl/velos.idl), for the server that writes
/// them and the clients that read them.
#include <cstdint>

namespace velos::transport {

/// AgentState.status; the values of crowd::AgentStatus (server/dds/WireConvert.cpp checks it).
namespace agent_status {
inline constexpr std::uint8_t kWaiting = 0;
inline constexpr std::uint8_t kResponding = 1;
inline constexpr std::uint8_t kMoving = 2;
inline constexpr std::uint8_t kInterrupted = 3;  ///< stopped by an MII
inline constexpr std::uint8_t kArrived = 4;
inline constexpr std::uint8_t kRemoved = 5;      ///< an avatar whose participant left
}  // namespace agent_status

/// AgentState.flags bits.
namespace agent_flag {
inline constexpr std::uint8_t kAvatar = 1;
inline constexpr std::uint8_t kCrew = 2;
inline constexpr std::uint8_t kOnStair = 4;
}  // namespace agent_flag

}  // namespace velos::transport
