#pragma once
/// The server's ears: every input topic, read between ticks. Puts inputs in the order they are
/// applied in, bounds each participant's rate, and tells who has gone silent.
#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <velosPubSubTypes.h>

#include "common/app/TokenBucket.hpp"
#include "idl/transport/Participant.hpp"
#include "server/session/SessionHost.hpp"

namespace velos::server {

struct IntakeOptions {
  double client_timeout{5.0};  ///< s without a heartbeat or an input before a participant is removed
  double max_rate{60.0};       ///< inputs per s a participant may send on average ...
  double burst{120.0};         ///< ... and at once
};

struct Rejection {
  std::uint32_t participant;
  std::string client, topic, why;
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
  /// Blocks up to `timeout` for an input to arrive (a paused server waits here).
  void wait(std::chrono::milliseconds timeout);

 private:
  bool admit(std::uint32_t participant, Clock::time_point now);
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
  std::map<std::uint32_t, app::TokenBucket> buckets_;
  std::map<std::uint32_t, Clock::time_point> last_heard_;
  std::map<std::string, eprosima::fastrtps::rtps::GuidPrefix_t> joined_from_;  // client key -> its DDS participant
};

}  // namespace velos::server
