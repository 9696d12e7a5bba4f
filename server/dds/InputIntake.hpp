#pragma once
/// The server's ears: every input topic, read between ticks. Puts inputs in the order they are
/// applied in, bounds each participant's rate, and tells who has gone silent.
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <velosPubSubTypes.h>

#include "common/app/TokenBucket.hpp"
#include "idl/transport/Participant.hpp"
#include "server/dds/OverRateNotices.hpp"
#include "server/dds/Rejection.hpp"
#include "server/session/SessionHost.hpp"

namespace velos::server {

struct IntakeOptions {
  double client_timeout{5.0};  ///< s without a heartbeat or an input before a participant is removed
  double max_rate{60.0};       ///< inputs per s a participant may send on average ...
  double burst{120.0};         ///< ... and at once
  /// Sea-state and heading changes the whole session may make per s, and at once: each rebuilds
  /// the ship's motion from its RAOs (about 0.12 s a rebuild for ropax-deck5-session, a pause in
  /// the ticks of everyone). The page sends a sea state and a heading together: a burst of 2.
  double sea_rate{1.0};
  double sea_burst{2.0};
  /// Secure sessions: why a join may not go ahead, given the DDS participant that wrote it
  /// (server/security/Roster); empty if it may. It may rewrite the join (the name on the certificate).
  std::function<std::string(Join&, const eprosima::fastrtps::rtps::GuidPrefix_t&)> admit_join;
};

class InputIntake {
 public:
  using Clock = std::chrono::steady_clock;
  InputIntake(transport::Participant& participant, IntakeOptions options);

  /// Takes everything that has arrived. `inputs` gets them in the order to apply them: joins in
  /// the order they came, then by participant id and, per participant, by its sequence number.
  /// An input goes to `rejected` instead when it claims a participant that is not in `present`,
  /// or comes from another DDS participant than the one that joined as it (no client can act as
  /// another), or is over its participant's rate.
  void poll(Clock::time_point now, const std::vector<ParticipantInfo>& present, std::vector<Input>& inputs,
            std::vector<Rejection>& rejected);
  /// Of `present`, the participants not heard from for the timeout (each reported once).
  std::vector<std::uint32_t> timed_out(const std::vector<ParticipantInfo>& present, Clock::time_point now);
  /// Which DDS participant each present client joined from (recorded at checkpoints) ...
  [[nodiscard]] std::map<std::string, std::array<std::uint8_t, 12>> joined_from() const;
  /// ... and given back to a resumed server, so that the clients it had go on as they were.
  void restore_joined_from(const std::map<std::string, std::array<std::uint8_t, 12>>& joined);
  /// The inputs a resumed server applied again: their senders' inputs up to these are not taken twice.
  void restore_applied(const std::vector<Input>& applied);
  /// The refusals for rate not yet told (OverRateNotices), at the session's end.
  void flush_notices(std::vector<Rejection>& rejected) { notices_.flush(rejected); }
  /// Blocks up to `timeout` for an input to arrive (a paused server waits here).
  void wait(std::chrono::milliseconds timeout);

 private:
  bool admit(std::uint32_t participant, Clock::time_point now);
  /// Why `control` may not be applied now by its rate; empty if it may.
  std::string over_sea_rate(const SessionControl& control, Clock::time_point now);
  /// Why an input claiming `participant`, written by `writer`, is not from it; empty if it is.
  std::string impostor(std::uint32_t participant, const eprosima::fastrtps::rtps::GuidPrefix_t& writer,
                       const std::vector<ParticipantInfo>& present) const;
  void heard(std::uint32_t participant, Clock::time_point now) { last_heard_[participant] = now; }

  IntakeOptions options_;
  transport::Reader<JoinPubSubType> join_;
  transport::Reader<LeavePubSubType> leave_;
  transport::Reader<HeartbeatPubSubType> heartbeat_;
  transport::Reader<AvatarInputPubSubType> avatar_;
  transport::Reader<CrewActionPubSubType> crew_;
  transport::Reader<SessionControlPubSubType> control_;
  transport::Reader<HazardInputPubSubType> hazard_;
  std::map<std::uint32_t, app::TokenBucket> buckets_;
  OverRateNotices notices_;
  std::optional<app::TokenBucket> sea_bucket_;
  std::map<std::uint32_t, Clock::time_point> last_heard_;
  // (participant, input type) -> the newest seq a resumed server applied again from the recording
  std::map<std::pair<std::uint32_t, std::size_t>, std::uint64_t> applied_seq_;
  std::map<std::string, eprosima::fastrtps::rtps::GuidPrefix_t> joined_from_;  // client key -> its DDS participant
};

}  // namespace velos::server
