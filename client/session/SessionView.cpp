#include "client/session/SessionView.hpp"

#include <algorithm>

#include "idl/transport/Topics.hpp"

namespace velos::client {

SessionView::SessionView(transport::Participant& participant, ViewOptions options)
    : session_reader_(participant, transport::kSessionTopic, transport::kSessionQos),
      frame_reader_(participant, options.reliable_frames ? transport::kAgentsReliableTopic : transport::kAgentsTopic,
                    options.reliable_frames ? transport::kRecorderQos : transport::kStreamQos),
      event_reader_(participant, transport::kEventsTopic, transport::kEventsQos),
      ship_reader_(participant, transport::kShipTopic,
                   transport::TopicQos{transport::Reliability::BestEffort, transport::Durability::Volatile, false,
                                       std::max(1, options.ship_history)}) {}

bool SessionView::poll() {
  bool any = false;
  SessionInfo info;
  while (session_reader_.take(info)) {
    session_ = info;
    any = true;
  }
  Event e;
  while (event_reader_.take(e)) {
    ++events_;
    if (on_event) on_event(e);
    any = true;
  }
  ShipState ship;
  while (ship_reader_.take(ship)) {
    if (on_ship) on_ship(ship);
    any = true;
  }
  while (frame_reader_.take(scratch_)) {
    if (frames_.add(scratch_) && on_frame) on_frame(*frames_.frame());
    any = true;
  }
  return any;
}

bool SessionView::wait_and_poll(std::chrono::milliseconds timeout) {
  // Three readers, one wait: wait on frames (the frequent topic), then poll all.
  frame_reader_.wait(timeout);
  return poll();
}

}  // namespace velos::client
