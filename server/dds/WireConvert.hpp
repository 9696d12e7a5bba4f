#pragma once
/// From the core's state to the wire's types.
#include <cstdint>
#include <vector>

#include <velosPubSubTypes.h>

#include "common/crowd/Simulation.hpp"
#include "idl/transport/AgentCodes.hpp"
#include "idl/transport/Topics.hpp"
#include "server/session/SessionHost.hpp"

namespace velos::server {

/// The ids sent at this tick: every agent but the avatars that left kRemovedAvatarShown ago.
[[nodiscard]] std::vector<std::uint32_t> ids_on_the_wire(const crowd::Simulation& sim);

/// The tick's agents on the wire (ids_on_the_wire) in id order, split into chunks of at most
/// `per_chunk` (at least one chunk, empty for an empty crowd). `stamp_ns` goes into every chunk.
void to_wire(const crowd::Simulation& sim, std::uint64_t stamp_ns, std::vector<AgentFrame>& chunks,
             std::size_t per_chunk = transport::kAgentsPerChunk);
void to_wire(const crowd::Simulation& sim, ShipState& out);

/// CLOCK_MONOTONIC in ns: the same clock in every process of this host.
[[nodiscard]] std::uint64_t monotonic_ns();

}  // namespace velos::server
