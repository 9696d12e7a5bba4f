#pragma once
/// The authoritative session, without the transport: the scene's run, its participants and their
/// avatars, and every input applied at a tick boundary. What the server runs live and what a
/// replay runs again from a recording: the same inputs at the same ticks give the same state.
#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <velosPubSubTypes.h>

#include "common/scene/ScenarioRun.hpp"
#include "common/scene/Scene.hpp"
#include "common/scene/World.hpp"

namespace velos::server {

/// Everything a client can ask of the server.
using Input = std::variant<Join, Leave, AvatarInput, CrewAction, SessionControl, HazardInput>;

/// The topic an input came on (velos/join, ...), for messages and the recording.
[[nodiscard]] const char* topic_of(const Input& input);
/// The participant an input claims to come from (0 for a Join).
[[nodiscard]] std::uint32_t sender_of(const Input& input);
/// A one-line description of an input, for logs and the recording.
[[nodiscard]] std::string describe(const Input& input);

/// s of simulated time an avatar that left is still sent, with status removed: long enough for
/// every client to see it go; then its slot is no longer sent (frames do not grow with every join).
inline constexpr double kRemovedAvatarShown = 2.0;

/// Slots avatars may hold in a run's crowd: those present, and those that left too recently to
/// give their slot to a newcomer (Simulation::add_avatar reuses a slot avatar_reuse_after later).
inline constexpr std::uint32_t kMaxAvatarSlots = 256;

/// s of simulated time after a participant left (or timed out) before its id goes to a newcomer
/// (or at once after a reset). Ids are reused so that the keyed input readers (keyed by
/// participant) and the server's tables see only as many ids as are present at once, whatever
/// the joins a session has had; the wait lets the inputs the old one still had in flight arrive
/// and be refused first (they come from another DDS participant than the new one's).
inline constexpr double kParticipantReuseAfter = 10.0;

/// Where in a session something happened: its run (resets so far) and tick. Ordered.
using SessionTick = std::pair<std::uint32_t, std::uint64_t>;

struct HostOptions {
  std::uint64_t seed{1};
  bool wait_start{false};        ///< start in SESSION_WAITING until a designer sends START
  double avatar_speed{1.5};      ///< m/s: the fastest an avatar moves
  std::uint32_t max_participants{64};
  double speed{1.0};             ///< simulated s per wall-clock s; 0: as fast as possible
  unsigned threads{1};           ///< for the crowd's step (results do not depend on it)
};

class SessionHost {
 public:
  /// Builds the scene's world and its run for `options.seed`. Throws scene::InputError.
  SessionHost(scene::Scene scene, HostOptions options);

  /// Applies `input` now, between ticks. A bad input changes nothing and makes an EVENT_REJECTED
  /// saying why; nothing a client sends can make this throw.
  void apply(const Input& input);
  /// Removes a participant that stopped sending (the transport decides when): as a Leave.
  void time_out(std::uint32_t participant);
  /// One tick, if the session is running or steps are pending (CONTROL_STEP while paused).
  /// Returns true if it stepped.
  bool step();
  /// An event made outside the host (the transport's rejections), numbered in sequence.
  void reject(std::uint32_t participant, const std::string& client, const std::string& subject,
              const std::string& why);

  [[nodiscard]] bool wants_step() const;
  [[nodiscard]] bool finished() const { return status_ == SessionStatus::SESSION_FINISHED; }
  [[nodiscard]] SessionStatus status() const { return status_; }
  /// Simulated seconds per wall-clock second requested (live sessions); 0: as fast as possible.
  [[nodiscard]] double speed() const { return speed_; }
  [[nodiscard]] const crowd::Simulation& sim() const { return run_->sim; }
  [[nodiscard]] const scene::Scene& scene() const { return scene_; }
  [[nodiscard]] std::uint64_t seed() const { return seed_; }
  /// The population of each agent of the crowd, by id (avatars are not in it).
  [[nodiscard]] const std::vector<std::string>& group_names() const { return run_->group_names; }
  /// s into the ship's motion record this run started at.
  [[nodiscard]] double motion_offset() const { return run_->motion_offset; }
  [[nodiscard]] const std::vector<ParticipantInfo>& participants() const { return participants_; }
  [[nodiscard]] const ParticipantInfo* participant(std::uint32_t id) const;
  /// When the present participant `id` joined (a reused id: its newest join); nullopt if absent.
  [[nodiscard]] std::optional<SessionTick> joined_at(std::uint32_t id) const;
  [[nodiscard]] SessionInfo session_info() const;
  /// Events since the last call, in order.
  std::vector<Event> take_events();
  /// True once after something that a late joiner needs a fresh frame for (a join, a reset).
  bool take_frame_request();
  /// True once after the session's state (status, participants, sea state) changed.
  bool take_info_changed();
  /// Set by a bump of the session (reset, stop): the loop re-anchors its clock.
  [[nodiscard]] std::uint64_t generation() const { return generation_; }
  /// The pace the server's command line asks for (a resumed session); inputs change it as ever.
  void set_speed(double speed) {
    speed_ = speed;
    ++generation_;
  }
  /// A resumed session numbers its events on from the recording's last (the rejections of the
  /// transport are not inputs, so a re-run of the inputs alone does not count them).
  void continue_events_after(std::uint64_t seq) { next_event_ = std::max(next_event_, seq + 1); }
  /// How many times the session was reset: its ticks start again from 0 at each reset.
  [[nodiscard]] std::uint32_t resets() const { return resets_; }

 private:
  void on_join(const Join& j);
  void on_leave(const Leave& l);
  void on_avatar(const AvatarInput& a);
  void on_crew(const CrewAction& c);
  void on_control(const SessionControl& c);
  void on_hazard(const HazardInput& h);
  void remove(std::uint32_t participant, const char* why);
  /// The lowest id that left kParticipantReuseAfter ago (or before a reset), else a new one.
  [[nodiscard]] std::uint32_t take_participant_id();
  [[nodiscard]] SessionTick now() const { return {resets_, run_->sim.tick()}; }
  void rebuild_run(std::uint64_t seed);
  /// Events for the hazard time-table rows the last step applied.
  void collect_hazard_rows();
  void spawn_avatar(ParticipantInfo& p);
  struct SeaState {
    double hs{0.0}, tp{0.0}, heading{0.0};  // m, s, rad; zeros when the motion is not from RAOs
  };
  [[nodiscard]] SeaState sea() const;
  void set_sea_state(double hs, double tp, double heading_rad);
  void index_groups();
  void block_area(const ParticipantInfo& p, const CrewAction& c, bool block);
  /// The decks' navigation again: the scene's doors as they are now, plus the blocked areas.
  void rebuild_navigation();
  /// The participant `id`, or nullptr with a rejection made.
  const ParticipantInfo* sender(std::uint32_t id, const char* topic);
  Event& emit(EventKind kind, std::uint32_t participant = 0, std::int32_t agent = -1);
  void reject_input(const Input& input, const std::string& why);
  void collect_simulation_events();
  [[nodiscard]] std::uint16_t deck_for(const ParticipantInfo& p, std::int32_t deck) const;

  scene::Scene scene_;
  HostOptions options_;
  scene::World world_;
  std::unique_ptr<scene::Run> run_;  // a Simulation does not move: replaced whole on a reset
  std::size_t hazard_rows_seen_{0};  // of run_->hazards->log(): those collect_hazard_rows() has seen
  std::uint64_t seed_;
  SessionStatus status_;
  double speed_;
  std::uint64_t steps_pending_{0};
  std::vector<ParticipantInfo> participants_;  // present ones, in id order
  std::uint32_t next_participant_{1};
  std::map<std::uint32_t, SessionTick> joined_at_;  // present ids -> their join
  std::map<std::uint32_t, SessionTick> left_at_;    // ids that left, not yet reused -> when
  std::uint64_t next_event_{1};
  std::vector<Event> events_;
  bool frame_request_{true};
  bool info_changed_{true};
  std::uint64_t generation_{0};
  std::uint32_t resets_{0};
  std::uint32_t avatars_spawned_{0};  // in this run, present or gone
  std::map<std::string, std::vector<std::uint32_t>> groups_;  // population name -> agent ids
  std::vector<nav::Door> blocked_;   // areas blocked by crew, as closed doors
  std::uint32_t next_area_{1};
};

}  // namespace velos::server
