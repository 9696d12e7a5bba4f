#include "server/dds/SessionPublisher.hpp"

#include "idl/transport/Topics.hpp"
#include "server/dds/WireConvert.hpp"

namespace velos::server {

SessionPublisher::SessionPublisher(transport::Participant& participant)
    : session_(participant, transport::kSessionTopic, transport::kSessionQos),
      agents_(participant, transport::kAgentsTopic, transport::kStreamQos),
      reliable_agents_(participant, transport::kAgentsReliableTopic, transport::kRecorderQos),
      ship_(participant, transport::kShipTopic, transport::kStreamQos),
      events_(participant, transport::kEventsTopic, transport::kEventsQos) {}

bool SessionPublisher::publish_session(const SessionInfo& info) {
  SessionInfo copy = info;
  copy.frame_chunks(static_cast<uint32_t>(chunks_.empty() ? 1 : chunks_.size()));
  const bool ok = session_.write(copy);
  if (!ok) ++stats_.failed_writes;
  return ok;
}

void SessionPublisher::publish_frame(const crowd::Simulation& sim, std::uint64_t stamp_ns) {
  to_wire(sim, stamp_ns, chunks_);
  to_wire(sim, ship_state_);
  for (auto& c : chunks_)
    if (!agents_.write(c)) ++stats_.failed_writes;
  // The reliable copy only when a recorder listens: it costs a second serialisation. Its history
  // is bounded and a full one fails the write after a short block. Then the rest of the tick is
  // not tried (each try would block again), and the copy is skipped until the recorders have
  // acknowledged everything: a stalled recorder loses ticks (counted) but never stalls the
  // simulation for more than one blocked write.
  if (reliable_agents_.matched() > 0 &&
      (!recorder_stalled_ || reliable_agents_.wait_for_acknowledgments(std::chrono::milliseconds(0)))) {
    recorder_stalled_ = false;
    for (auto& c : chunks_)
      if (!reliable_agents_.write(c)) {
        ++stats_.failed_writes;
        recorder_stalled_ = true;
        break;
      }
    stats_.reliable_frames += !recorder_stalled_;
  } else if (recorder_stalled_) {
    ++stats_.reliable_skipped;
  }
  if (!ship_.write(ship_state_)) ++stats_.failed_writes;
  ++stats_.frames;
}

void SessionPublisher::publish_events(std::vector<Event>& events) {
  for (auto& e : events)
    if (!events_.write(e)) ++stats_.failed_writes;
}

bool SessionPublisher::flush_frames(std::chrono::milliseconds timeout) {
  return reliable_agents_.matched() == 0 || reliable_agents_.wait_for_acknowledgments(timeout);
}

bool SessionPublisher::flush(std::chrono::milliseconds timeout) {
  const bool a = session_.wait_for_acknowledgments(timeout);
  const bool b = events_.wait_for_acknowledgments(timeout);
  const bool c = flush_frames(timeout);
  return a && b && c;
}

}  // namespace velos::server
