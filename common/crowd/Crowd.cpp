#include "common/crowd/Crowd.hpp"

#include <algorithm>

namespace velos::crowd {

const char* to_string(AgentStatus s) {
  switch (s) {
    case AgentStatus::Waiting: return "waiting";
    case AgentStatus::Responding: return "responding";
    case AgentStatus::Moving: return "moving";
    case AgentStatus::Interrupted: return "interrupted";
    case AgentStatus::Arrived: return "arrived";
    case AgentStatus::Removed: return "removed";
  }
  return "unknown";
}

std::size_t Crowd::add(const AgentSpec& a) {
  const std::size_t slot = size();
  for_each_column([](auto& column) { column.emplace_back(); });
  id[slot] = static_cast<std::uint32_t>(slot);
  assign(slot, a);
  return slot;
}

void Crowd::assign(std::size_t slot, const AgentSpec& a) {
  position[slot] = a.position;
  velocity[slot] = Vec2::Zero();
  deck[slot] = a.deck;
  max_speed[slot] = a.max_speed;
  max_force[slot] = a.max_force;
  mind[slot] = a.mind;
  group[slot] = a.group;
  leader[slot] = a.leader;
  role[slot] = a.role;
  demographic[slot] = a.demographic;
  stairs_up_speed[slot] = a.stairs_up_speed;
  stairs_down_speed[slot] = a.stairs_down_speed;
  goal[slot] = a.goal;
  goal_deck[slot] = a.goal_deck == kSameDeck ? a.deck : a.goal_deck;
  route_stair[slot] = kNoStair;
  on_stair[slot] = kNoStair;
  stair_progress[slot] = 0.0;
  path[slot].clear();
  path_cursor[slot] = 0;
  needs_plan[slot] = 1;
  status[slot] = AgentStatus::Waiting;
  response_time[slot] = a.response_time;
  start_time[slot] = -1.0;
  arrival_time[slot] = -1.0;
  wander_angle[slot] = 0.0;
  rng_state[slot] = a.seed;
  mii_count[slot] = 0;
  time_in_mii[slot] = 0.0;
  time_slowed[slot] = 0.0;
  recovered_at[slot] = -1.0;
  over_threshold[slot] = 0;
}

namespace {
template <typename T>
void permute_column(std::vector<T>& column, std::span<const std::uint32_t> order) {
  std::vector<T> out;
  out.reserve(column.size());
  for (std::uint32_t from : order) out.push_back(std::move(column[from]));
  column = std::move(out);
}
}  // namespace

void Crowd::permute(std::span<const std::uint32_t> order) {
  for_each_column([&](auto& column) { permute_column(column, order); });
}

std::size_t Crowd::arrived_count() const {
  return static_cast<std::size_t>(std::count(status.begin(), status.end(), AgentStatus::Arrived));
}

}  // namespace velos::crowd
