#include "client/session/FrameAssembler.hpp"

#include <algorithm>

#include "idl/transport/Topics.hpp"

namespace velos::client {

bool FrameAssembler::add(const AgentFrame& c) {
  // Whatever a publisher claims: no more chunks, agents or memory than the wire allows.
  if (c.chunks() == 0 || c.chunk() >= c.chunks() || c.chunks() > transport::kMaxChunks ||
      c.agents().size() > transport::kAgentsPerChunk ||
      std::size_t{c.total()} > std::size_t{c.chunks()} * transport::kAgentsPerChunk ||
      std::size_t{c.first()} + c.agents().size() > c.total()) {
    ++malformed_;
    return false;
  }
  if (frame_ && c.tick() == frame_->tick) return false;  // a late copy of the tick just shown
  auto [it, fresh] = pending_.try_emplace(c.tick());
  Pending& p = it->second;
  if (fresh) {
    p.frame.tick = c.tick();
    p.frame.sim_time = c.sim_time();
    p.frame.stamp_ns = c.stamp_ns();
    p.frame.agents.assign(c.total(), AgentState{});
    p.chunks = c.chunks();
    p.received.assign(p.chunks, 0);
    if (pending_.size() > kMaxPending) {  // give up the oldest
      pending_.erase(pending_.begin());
      ++missed_;
    }
    if (pending_.find(c.tick()) == pending_.end()) return false;  // it was the oldest itself
  }
  if (c.chunks() != p.chunks || c.total() != p.frame.agents.size()) {
    ++malformed_;
    return false;
  }
  if (p.received[c.chunk()]) return false;
  p.received[c.chunk()] = 1;
  ++p.received_count;
  std::copy(c.agents().begin(), c.agents().end(), p.frame.agents.begin() + c.first());
  if (p.received_count < p.chunks) return false;
  frame_ = std::move(p.frame);
  // Ticks come whole in order: those before this one that are still not whole never will be.
  // (After a reset of the session its ticks start again from 0: the older pending ones are gone.)
  const auto done = pending_.find(c.tick());
  missed_ += static_cast<std::uint64_t>(std::distance(pending_.begin(), done));
  pending_.erase(pending_.begin(), std::next(done));
  ++completed_;
  return true;
}

}  // namespace velos::client
