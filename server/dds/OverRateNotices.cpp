#include "server/dds/OverRateNotices.hpp"

#include "idl/transport/RefusedNotice.hpp"

namespace velos::server {

Rejection OverRateNotices::notice(std::uint32_t participant, const std::string& topic, std::uint64_t count) const {
  return {participant, "", topic, transport::refused_notice(max_rate_, count)};
}

void OverRateNotices::refused(std::uint32_t participant, const std::string& topic, Clock::time_point now,
                              std::vector<Rejection>& out) {
  auto [it, fresh] = tallies_.try_emplace({participant, topic});
  Tally& t = it->second;
  if (fresh || now - t.told >= every_) {
    out.push_back(notice(participant, topic, t.untold + 1));
    t.told = now;
    t.untold = 0;
  } else {
    ++t.untold;
  }
}

void OverRateNotices::due(Clock::time_point now, std::vector<Rejection>& out) {
  for (auto it = tallies_.begin(); it != tallies_.end();) {
    Tally& t = it->second;
    if (now - t.told < every_) {
      ++it;
      continue;
    }
    if (t.untold == 0) {  // a quiet second: forgotten, so the map stays as large as the floods
      it = tallies_.erase(it);
      continue;
    }
    out.push_back(notice(it->first.first, it->first.second, t.untold));
    t.told = now;
    t.untold = 0;
    ++it;
  }
}

void OverRateNotices::flush(std::vector<Rejection>& out) {
  for (auto& [key, t] : tallies_)
    if (t.untold > 0) out.push_back(notice(key.first, key.second, t.untold));
  tallies_.clear();
}

}  // namespace velos::server
