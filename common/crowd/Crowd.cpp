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
  id.push_back(static_cast<std::uint32_t>(position.size()));
  position.push_back(a.position);
  velocity.push_back(Vec2::Zero());
  deck.push_back(a.deck);
  max_speed.push_back(a.max_speed);
  max_force.push_back(a.max_force);
  mind.push_back(a.mind);
  group.push_back(a.group);
  leader.push_back(a.leader);
  role.push_back(a.role);
  demographic.push_back(a.demographic);
  stairs_up_speed.push_back(a.stairs_up_speed);
  stairs_down_speed.push_back(a.stairs_down_speed);
  goal.push_back(a.goal);
  goal_deck.push_back(a.goal_deck == kSameDeck ? a.deck : a.goal_deck);
  route_stair.push_back(kNoStair);
  on_stair.push_back(kNoStair);
  stair_progress.push_back(0.0);
  path.emplace_back();
  path_cursor.push_back(0);
  needs_plan.push_back(1);
  status.push_back(AgentStatus::Waiting);
  response_time.push_back(a.response_time);
  start_time.push_back(-1.0);
  arrival_time.push_back(-1.0);
  wander_angle.push_back(0.0);
  rng_state.push_back(a.seed);
  mii_count.push_back(0);
  time_in_mii.push_back(0.0);
  time_slowed.push_back(0.0);
  recovered_at.push_back(-1.0);
  over_threshold.push_back(0);
  return position.size() - 1;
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
  // A column added to Crowd must be added here too: this fails to compile until it is.
  static_assert(sizeof(Crowd) == 32 * sizeof(std::vector<int>), "Crowd::permute must move every column");
  auto p = [&](auto& column) { permute_column(column, order); };
  p(id); p(position); p(velocity); p(deck); p(max_speed); p(max_force);
  p(mind); p(group); p(leader); p(role); p(demographic);
  p(stairs_up_speed); p(stairs_down_speed);
  p(goal); p(goal_deck); p(route_stair); p(on_stair); p(stair_progress); p(path); p(path_cursor); p(needs_plan);
  p(status); p(response_time); p(start_time); p(arrival_time);
  p(wander_angle); p(rng_state);
  p(mii_count); p(time_in_mii); p(time_slowed); p(recovered_at); p(over_threshold);
}

std::size_t Crowd::arrived_count() const {
  return static_cast<std::size_t>(std::count(status.begin(), status.end(), AgentStatus::Arrived));
}

}  // namespace velos::crowd
