#pragma once
/// The agents, as arrays (structure of arrays): the step reads and writes whole columns.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/math/Vec.hpp"

namespace velos::crowd {

/// Waiting for the alarm; responding (the response time, before moving); moving; interrupted by
/// an MII; arrived at the goal; removed (an avatar whose participant left the session).
enum class AgentStatus : std::uint8_t { Waiting, Responding, Moving, Interrupted, Arrived, Removed };
[[nodiscard]] const char* to_string(AgentStatus s);

/// An avatar is moved by a participant of a session (its client), not by a mind; the others see
/// it and avoid it like anyone else.
enum class AgentRole : std::uint8_t { Passenger, Crew, Avatar };

inline constexpr std::int32_t kNoLeader = -1;
inline constexpr std::int32_t kNoStair = -1;
inline constexpr std::uint16_t kSameDeck = 0xFFFF;

/// What an agent starts with. Speeds in m/s, force (a steering acceleration) in m/s^2.
struct AgentSpec {
  Vec2 position{Vec2::Zero()};   ///< m, on its deck (ship frame x, y)
  Vec2 goal{Vec2::Zero()};       ///< m, on deck goal_deck: where it is going
  std::uint16_t deck{0};
  std::uint16_t goal_deck{kSameDeck};  ///< the goal's deck; kSameDeck: its own deck
  double max_speed{1.2};         ///< m/s, walking speed on flat floor; positive
  double stairs_up_speed{0.6};   ///< m/s along the slope, going up a stair
  double stairs_down_speed{0.7}; ///< m/s along the slope, going down
  double max_force{3.0};         ///< m/s^2; positive
  double response_time{0.0};     ///< s after the alarm before it moves
  std::uint16_t mind{0};         ///< index into the simulation's minds
  std::uint32_t group{0};        ///< population or family group; 0 = none
  std::int32_t leader{kNoLeader};  ///< the agent it follows or pursues (Leader Follow, Pursuit, ...)
  AgentRole role{AgentRole::Passenger};
  std::uint16_t demographic{0};  ///< index into the demographics table, for reports
  std::uint64_t seed{0};         ///< its own random stream (Wander)
};

/// Columns are indexed by slot. An agent's id (its index when added) stays the same for the whole
/// run; its slot may change when the simulation reorders agents for memory locality: `id[slot]`.
/// (A departed avatar's id and slot go to a later avatar: Simulation::add_avatar.)
struct Crowd {
  std::vector<std::uint32_t> id;
  // Kinematics.
  std::vector<Vec2> position;
  std::vector<Vec2> velocity;
  std::vector<std::uint16_t> deck;
  std::vector<double> max_speed;
  std::vector<double> max_force;
  // Identity and mind.
  std::vector<std::uint16_t> mind;
  std::vector<std::uint32_t> group;
  std::vector<std::int32_t> leader;  ///< the leader's id, or kNoLeader
  std::vector<AgentRole> role;
  std::vector<std::uint16_t> demographic;
  std::vector<double> stairs_up_speed;
  std::vector<double> stairs_down_speed;
  // Goal and route.
  std::vector<Vec2> goal;
  std::vector<std::uint16_t> goal_deck;
  std::vector<std::int32_t> route_stair;  ///< the stair at the end of the current route, or kNoStair
  std::vector<std::int32_t> on_stair;     ///< the stair it is walking, or kNoStair
  std::vector<double> stair_progress;     ///< m walked along it
  std::vector<std::vector<Vec2>> path;  ///< corridor corners from the start to the goal; empty: straight
  std::vector<std::uint32_t> path_cursor;  ///< index of the next corner
  std::vector<std::uint8_t> needs_plan;
  // State and timing.
  std::vector<AgentStatus> status;
  std::vector<double> response_time;
  std::vector<double> start_time;    ///< s: when it started moving; negative before
  std::vector<double> arrival_time;  ///< s; negative while not arrived
  // Wander's random walk.
  std::vector<double> wander_angle;
  std::vector<std::uint64_t> rng_state;
  // Ship-motion effects.
  std::vector<std::uint32_t> mii_count;
  std::vector<double> time_in_mii;     ///< s spent stopped by MIIs, recovery included
  std::vector<double> time_slowed;     ///< s lost to the ship's motion slowing (integral of 1 - its speed factor; hazard zones not counted)
  std::vector<double> recovered_at;    ///< s: end of the current MII's recovery
  std::vector<std::uint8_t> over_threshold;  ///< a tipping coefficient is above its MII threshold

  [[nodiscard]] std::size_t size() const { return position.size(); }
  /// Appends an agent and returns its index (= its id, and its slot until a reorder).
  std::size_t add(const AgentSpec& spec);
  /// Slot `slot` (its id kept) starts over as a new agent made from `spec`.
  void assign(std::size_t slot, const AgentSpec& spec);
  /// Reorders the agents: new slot k holds what slot `order[k]` held. `order` is a permutation.
  void permute(std::span<const std::uint32_t> order);
  [[nodiscard]] std::size_t arrived_count() const;

 private:
  /// `f(column)` for every column. A column added to Crowd must be added here too: this fails to
  /// compile until it is.
  template <typename F>
  void for_each_column(F&& f) {
    static_assert(sizeof(Crowd) == 32 * sizeof(std::vector<int>), "Crowd::for_each_column must visit every column");
    f(id); f(position); f(velocity); f(deck); f(max_speed); f(max_force);
    f(mind); f(group); f(leader); f(role); f(demographic);
    f(stairs_up_speed); f(stairs_down_speed);
    f(goal); f(goal_deck); f(route_stair); f(on_stair); f(stair_progress); f(path); f(path_cursor); f(needs_plan);
    f(status); f(response_time); f(start_time); f(arrival_time);
    f(wander_angle); f(rng_state);
    f(mii_count); f(time_in_mii); f(time_slowed); f(recovered_at); f(over_threshold);
  }
};

}  // namespace velos::crowd
