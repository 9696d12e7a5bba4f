#include "server/dds/InputIntake.hpp"

#include <algorithm>
#include <cstdio>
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
      leave_(p, transport::kLeaveTopic, transport::kLeaveReaderQos),
      heartbeat_(p, transport::kHeartbeatTopic, transport::kHeartbeatQos),
      avatar_(p, transport::kAvatarTopic, transport::kInputReaderQos),
      crew_(p, transport::kCrewTopic, transport::kInputReaderQos),
      control_(p, transport::kControlTopic, transport::kInputReaderQos),
      hazard_(p, transport::kHazardTopic, transport::kInputReaderQos),
      notices_(options.max_rate) {}

bool InputIntake::admit(std::uint32_t participant, Clock::time_point now) {
  return buckets_.try_emplace(participant, options_.max_rate, options_.burst, now).first->second.take(now);
}

std::string InputIntake::over_sea_rate(const SessionControl& c, Clock::time_point now) {
  if (c.kind() != ControlKind::CONTROL_SEA_STATE && c.kind() != ControlKind::CONTROL_HEADING) return {};
  if (!sea_bucket_) sea_bucket_.emplace(options_.sea_rate, options_.sea_burst, now);
  if (sea_bucket_->take(now)) return {};
  char why[160];
  std::snprintf(why, sizeof why, "sea-state and heading changes: at most %g per s in the session (each rebuilds the ship's motion)",
                options_.sea_rate);
  return why;
}

std::string InputIntake::impostor(std::uint32_t participant, const eprosima::fastrtps::rtps::GuidPrefix_t& writer,
                                  const std::vector<ParticipantInfo>& present) const {
  for (const auto& p : present) {
    if (p.id() != participant) continue;
    const auto it = joined_from_.find(p.client());
    if (it != joined_from_.end() && it->second == writer) return {};
    return "participant " + std::to_string(participant) + " joined from another DDS participant: no client may act as another";
  }
  return "no participant " + std::to_string(participant) + " in this session (join first)";
}

void InputIntake::poll(Clock::time_point now, const std::vector<ParticipantInfo>& present, std::vector<Input>& inputs,
                       std::vector<Rejection>& rejected) {
  inputs.clear();
  rejected.clear();
  eprosima::fastdds::dds::SampleInfo info;
  Heartbeat hb;
  while (heartbeat_.take(hb, info))
    if (impostor(hb.participant(), info.sample_identity.writer_guid().guidPrefix, present).empty()) heard(hb.participant(), now);

  Join j;
  while (join_.take(j, info)) {
    const auto& writer = info.sample_identity.writer_guid().guidPrefix;
    // Joins are transient-local: a resumed server gets those of its clients again.
    if (const auto it = joined_from_.find(j.client()); it != joined_from_.end() && it->second == writer &&
        std::any_of(present.begin(), present.end(), [&](const ParticipantInfo& p) { return p.client() == j.client(); }))
      continue;
    if (options_.admit_join) {
      if (std::string why = options_.admit_join(j, writer); !why.empty()) {
        rejected.push_back({0, j.client().substr(0, 128), transport::kJoinTopic, std::move(why)});
        continue;
      }
    }
    // Every writer of one client shares its DDS participant's GUID prefix: what its inputs are
    // checked against. The first join of a key counts (a second is rejected by the host anyway).
    if (joined_from_.size() < 4096) joined_from_.try_emplace(j.client(), writer);
    inputs.emplace_back(j);
  }
  const std::size_t joins = inputs.size();
  auto take_all = [&](auto& reader, auto sample) {
    while (reader.take(sample, info)) {
      const std::uint32_t who = sample.participant();
      if (std::string why = impostor(who, info.sample_identity.writer_guid().guidPrefix, present); !why.empty()) {
        rejected.push_back({who, "", topic_of(Input(sample)), std::move(why)});
        continue;
      }
      heard(who, now);
      if constexpr (!std::is_same_v<decltype(sample), Leave>) {
        // Transient-local inputs: a resumed server gets again, from each writer's history, what
        // the recording says was applied before; it is not applied twice.
        const auto it = applied_seq_.find({who, Input(sample).index()});
        if (it != applied_seq_.end() && sample.seq() <= it->second) continue;
      }
      if (admit(who, now)) {
        if constexpr (std::is_same_v<decltype(sample), SessionControl>) {
          if (std::string why = over_sea_rate(sample, now); !why.empty()) {
            rejected.push_back({who, "", transport::kControlTopic, std::move(why)});
            continue;
          }
        }
        inputs.emplace_back(sample);
      } else {
        notices_.refused(who, topic_of(Input(sample)), now, rejected);
      }
    }
  };
  take_all(avatar_, AvatarInput{});
  take_all(crew_, CrewAction{});
  take_all(control_, SessionControl{});
  take_all(hazard_, HazardInput{});
  take_all(leave_, Leave{});
  notices_.due(now, rejected);
  std::stable_sort(inputs.begin() + static_cast<std::ptrdiff_t>(joins), inputs.end(), [](const Input& a, const Input& b) {
    const auto pa = sender_of(a), pb = sender_of(b);
    return pa != pb ? pa < pb : seq_of(a) < seq_of(b);
  });
}

std::vector<std::uint32_t> InputIntake::timed_out(const std::vector<ParticipantInfo>& present, Clock::time_point now) {
  // Forget who has gone (and joins that were refused): these maps stay as large as the session.
  auto is_present = [&](std::uint32_t id) {
    return std::any_of(present.begin(), present.end(), [&](const ParticipantInfo& p) { return p.id() == id; });
  };
  std::erase_if(buckets_, [&](const auto& b) { return !is_present(b.first); });
  std::erase_if(last_heard_, [&](const auto& h) { return !is_present(h.first); });
  std::erase_if(applied_seq_, [&](const auto& l) { return !is_present(l.first.first); });
  std::erase_if(joined_from_, [&](const auto& j) {
    return std::none_of(present.begin(), present.end(), [&](const ParticipantInfo& p) { return p.client() == j.first; });
  });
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

std::map<std::string, std::array<std::uint8_t, 12>> InputIntake::joined_from() const {
  std::map<std::string, std::array<std::uint8_t, 12>> out;
  for (const auto& [client, prefix] : joined_from_) std::copy_n(prefix.value, 12, out[client].begin());
  return out;
}

void InputIntake::restore_joined_from(const std::map<std::string, std::array<std::uint8_t, 12>>& joined) {
  for (const auto& [client, bytes] : joined) {
    eprosima::fastrtps::rtps::GuidPrefix_t prefix;
    std::copy_n(bytes.begin(), 12, prefix.value);
    joined_from_[client] = prefix;
  }
}

void InputIntake::restore_applied(const std::vector<Input>& applied) {
  for (const Input& in : applied)
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (!std::is_same_v<T, Join> && !std::is_same_v<T, Leave>) {
            auto& last = applied_seq_[{v.participant(), in.index()}];
            last = std::max(last, v.seq());
          }
        },
        in);
}

void InputIntake::wait(std::chrono::milliseconds timeout) {
  // Inputs come on six topics; the ones that matter while paused are control and crew. Waiting
  // on one of them and polling all after is enough: the wait is short.
  control_.wait(timeout);
}

}  // namespace velos::server
