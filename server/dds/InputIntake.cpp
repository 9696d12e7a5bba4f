#include "server/dds/InputIntake.hpp"

#include <algorithm>
#include <thread>

#include "idl/transport/Topics.hpp"

namespace velos::server {

namespace {
std::uint64_t seq_of(const Input& in) {
  return std::visit(
      [](const auto& v) -> std::uint64_t {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Join> || std::is_same_v<T, Leave>) return ~0ull;  // after its other inputs
        else return v.seq();
      },
      in);
}
}  // namespace

InputIntake::InputIntake(transport::Participant& p, IntakeOptions options)
    : options_(options),
      join_(p, transport::kJoinTopic, transport::kJoinReaderQos),
      leave_(p, transport::kLeaveTopic, transport::kInputQos),
      heartbeat_(p, transport::kHeartbeatTopic, transport::kHeartbeatQos),
      avatar_(p, transport::kAvatarTopic, transport::kInputQos),
      crew_(p, transport::kCrewTopic, transport::kInputQos),
      control_(p, transport::kControlTopic, transport::kInputQos) {}

bool InputIntake::admit(std::uint32_t participant, Clock::time_point now) {
  auto [it, fresh] = buckets_.try_emplace(participant, Bucket{options_.burst, now});
  Bucket& b = it->second;
  if (!fresh) {
    b.tokens = std::min(options_.burst, b.tokens + options_.max_rate * std::chrono::duration<double>(now - b.at).count());
    b.at = now;
  }
  if (b.tokens < 1.0) return false;
  b.tokens -= 1.0;
  return true;
}

void InputIntake::poll(Clock::time_point now, std::vector<Input>& inputs, std::vector<Rejection>& rejected) {
  inputs.clear();
  rejected.clear();
  Heartbeat hb;
  while (heartbeat_.take(hb)) heard(hb.participant(), now);

  Join j;
  while (join_.take(j)) inputs.emplace_back(j);
  const std::size_t joins = inputs.size();
  auto take_all = [&](auto& reader, auto sample) {
    while (reader.take(sample)) {
      const std::uint32_t who = sample.participant();
      heard(who, now);
      if (admit(who, now)) {
        inputs.emplace_back(sample);
      } else {
        std::string topic = topic_of(Input(sample));
        rejected.push_back({who, "", std::move(topic),
                            "more than " + std::to_string(static_cast<int>(options_.max_rate)) + " inputs per s"});
      }
    }
  };
  take_all(avatar_, AvatarInput{});
  take_all(crew_, CrewAction{});
  take_all(control_, SessionControl{});
  take_all(leave_, Leave{});
  std::stable_sort(inputs.begin() + static_cast<std::ptrdiff_t>(joins), inputs.end(), [](const Input& a, const Input& b) {
    const auto pa = sender_of(a), pb = sender_of(b);
    return pa != pb ? pa < pb : seq_of(a) < seq_of(b);
  });
}

std::vector<std::uint32_t> InputIntake::timed_out(const std::vector<ParticipantInfo>& present, Clock::time_point now) {
  std::vector<std::uint32_t> out;
  const auto limit = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.client_timeout));
  for (const auto& p : present) {
    auto [it, fresh] = last_heard_.try_emplace(p.id(), now);  // just joined: heard now
    if (!fresh && now - it->second > limit) {
      out.push_back(p.id());
      last_heard_.erase(it);
    }
  }
  return out;
}

void InputIntake::wait(std::chrono::milliseconds timeout) {
  // Inputs come on six topics; the ones that matter while paused are control and crew. Waiting
  // on one of them and polling all after is enough: the wait is short.
  control_.wait(timeout);
}

}  // namespace velos::server
