#include "tests/bench/SoakAudit.hpp"

#include <algorithm>
#include <variant>

#include "idl/transport/RefusedNotice.hpp"
#include "idl/transport/Topics.hpp"
#include "server/recorder/SessionRecording.hpp"

namespace velos::soak {

RecordingAudit audit_recording(const std::filesystem::path& file) {
  server::SessionReader reader(file);
  RecordingAudit a;
  const auto inputs = reader.inputs();
  a.inputs = inputs.size();
  for (const auto& r : inputs) {
    if (r.topic == server::kTimeoutTopic) {
      a.timed_out.insert(r.participant);
      continue;
    }
    if (!r.input) continue;
    ++a.applied;
    if (const auto* j = std::get_if<Join>(&*r.input)) ++a.joins[j->name()];
    if (const auto* l = std::get_if<Leave>(&*r.input)) a.left.insert(l->participant());
    if (const auto* m = std::get_if<AvatarInput>(&*r.input)) a.avatar_seqs[m->participant()].push_back(m->seq());
  }
  const auto events = reader.events();
  a.events = events.size();
  for (const auto& e : events)
    if (e.kind() == EventKind::EVENT_REJECTED && e.subject() == transport::kAvatarTopic)
      a.avatar_rejections[e.participant()] += transport::refused_count(e.detail());
  a.damage = reader.damage();
  return a;
}

FloodAccount account_flood(const RecordingAudit& audit, std::uint32_t participant, std::uint64_t sent) {
  FloodAccount f;
  f.sent = sent;
  if (const auto it = audit.avatar_seqs.find(participant); it != audit.avatar_seqs.end()) {
    auto seqs = it->second;
    std::sort(seqs.begin(), seqs.end());
    f.duplicates = static_cast<std::uint64_t>(seqs.end() - std::unique(seqs.begin(), seqs.end()));
    f.recorded = it->second.size();
  }
  if (const auto it = audit.avatar_rejections.find(participant); it != audit.avatar_rejections.end()) f.rejected = it->second;
  return f;
}

}  // namespace velos::soak
