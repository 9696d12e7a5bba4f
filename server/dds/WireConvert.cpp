#include "server/dds/WireConvert.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>

namespace velos::server {

namespace status = transport::agent_status;
static_assert(status::kWaiting == static_cast<std::uint8_t>(crowd::AgentStatus::Waiting) &&
                  status::kResponding == static_cast<std::uint8_t>(crowd::AgentStatus::Responding) &&
                  status::kMoving == static_cast<std::uint8_t>(crowd::AgentStatus::Moving) &&
                  status::kInterrupted == static_cast<std::uint8_t>(crowd::AgentStatus::Interrupted) &&
                  status::kArrived == static_cast<std::uint8_t>(crowd::AgentStatus::Arrived) &&
                  status::kRemoved == static_cast<std::uint8_t>(crowd::AgentStatus::Removed),
              "the wire's status codes are the core's AgentStatus values");

std::uint64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ull + static_cast<std::uint64_t>(ts.tv_nsec);
}

std::vector<std::uint32_t> ids_on_the_wire(const crowd::Simulation& sim) {
  const std::size_t n = sim.crowd().size();
  const auto shown = static_cast<std::uint64_t>(std::ceil(kRemovedAvatarShown / sim.dt()));
  std::vector<std::uint32_t> ids;
  ids.reserve(n);
  for (std::uint32_t id = 0; id < n; ++id) {
    const auto gone = sim.removed_at(id);
    if (gone && sim.tick() >= *gone + shown) continue;
    ids.push_back(id);
  }
  return ids;
}

void to_wire(const crowd::Simulation& sim, std::uint64_t stamp_ns, std::vector<AgentFrame>& chunks,
             std::size_t per_chunk) {
  const crowd::Crowd& c = sim.crowd();
  const std::vector<std::uint32_t> ids = ids_on_the_wire(sim);
  const std::size_t n = ids.size();
  const std::size_t count = std::max<std::size_t>(1, (n + per_chunk - 1) / per_chunk);
  chunks.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    AgentFrame& f = chunks[k];
    const std::size_t first = k * per_chunk, last = std::min(n, first + per_chunk);
    f.chunk(static_cast<uint16_t>(k));
    f.chunks(static_cast<uint16_t>(count));
    f.tick(sim.tick());
    f.sim_time(sim.time());
    f.stamp_ns(stamp_ns);
    f.first(static_cast<uint32_t>(first));
    f.total(static_cast<uint32_t>(n));
    auto& agents = f.agents();
    agents.resize(last - first);
    for (std::size_t k2 = first; k2 < last; ++k2) {
      const std::uint32_t id = ids[k2];
      const std::size_t i = sim.slot_of(id);
      AgentState& a = agents[k2 - first];
      a.id(id);
      a.deck(c.deck[i]);
      a.x(static_cast<float>(c.position[i].x()));
      a.y(static_cast<float>(c.position[i].y()));
      a.vx(static_cast<float>(c.velocity[i].x()));
      a.vy(static_cast<float>(c.velocity[i].y()));
      a.status(static_cast<uint8_t>(c.status[i]));
      std::uint8_t flags = 0;
      if (c.role[i] == crowd::AgentRole::Avatar) flags |= transport::agent_flag::kAvatar;
      if (c.role[i] == crowd::AgentRole::Crew) flags |= transport::agent_flag::kCrew;
      if (c.on_stair[i] != crowd::kNoStair) flags |= transport::agent_flag::kOnStair;
      a.flags(flags);
    }
  }
}

void to_wire(const crowd::Simulation& sim, ShipState& out) {
  const ship::ShipState& s = sim.ship();
  out.tick(sim.tick());
  out.sim_time(sim.time());
  for (int k = 0; k < 3; ++k) {
    out.translation()[k] = s.translation[k];
    out.rotation()[k] = s.rotation[k];
    out.velocity()[k] = s.velocity[k];
    out.angular_velocity()[k] = s.angular_velocity[k];
    out.acceleration()[k] = s.acceleration[k];
    out.angular_acceleration()[k] = s.angular_acceleration[k];
  }
}

}  // namespace velos::server
