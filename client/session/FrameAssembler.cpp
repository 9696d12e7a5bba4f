#include "client/session/FrameAssembler.hpp"

#include <algorithm>

namespace velos::client {

void FrameAssembler::start(const AgentFrame& c) {
  if (pending_open_ && received_count_ > 0) ++missed_;
  pending_open_ = true;
  pending_.tick = c.tick();
  pending_.sim_time = c.sim_time();
  pending_.stamp_ns = c.stamp_ns();
  pending_.agents.assign(c.total(), AgentState{});
  chunks_ = c.chunks();
  received_.assign(chunks_, 0);
  received_count_ = 0;
}

bool FrameAssembler::add(const AgentFrame& c) {
  if (c.chunks() == 0 || c.chunk() >= c.chunks() || std::size_t{c.first()} + c.agents().size() > c.total()) {
    ++malformed_;
    return false;
  }
  if (frame_ && c.tick() == frame_->tick && !pending_open_) return false;  // a late copy of a whole tick
  // Another tick (newer, or older after a reset of the session) replaces an unfinished one.
  if (!pending_open_ || c.tick() != pending_.tick) start(c);
  if (c.chunks() != chunks_ || c.total() != pending_.agents.size()) {
    ++malformed_;
    return false;
  }
  if (received_[c.chunk()]) return false;
  received_[c.chunk()] = 1;
  ++received_count_;
  std::copy(c.agents().begin(), c.agents().end(), pending_.agents.begin() + c.first());
  if (received_count_ < chunks_) return false;
  frame_ = std::move(pending_);
  pending_ = WholeFrame{};
  pending_open_ = false;
  ++completed_;
  return true;
}

}  // namespace velos::client
