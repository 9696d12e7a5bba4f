#pragma once
/// The words of the server's notice of inputs refused for their rate (server/dds/OverRateNotices),
/// and how a client reads back how many inputs one notice stands for. One place for both, so that
/// they cannot drift apart.
#include <cstdint>
#include <string>

namespace velos::transport {

/// "more than 60 inputs per s: 1 refused", or "...: 940 refused since the last notice".
inline std::string refused_notice(double max_rate, std::uint64_t count) {
  return "more than " + std::to_string(static_cast<int>(max_rate)) + " inputs per s: " + std::to_string(count) +
         (count == 1 ? " refused" : " refused since the last notice");
}

/// How many refused inputs a rejection's detail stands for: the N of "...: N refused", else 1.
inline std::uint64_t refused_count(const std::string& why) {
  const auto at = why.find(" refused");
  const auto colon = why.rfind(": ", at);
  if (at == std::string::npos || colon == std::string::npos || colon + 2 >= at) return 1;
  const std::string digits = why.substr(colon + 2, at - colon - 2);
  if (digits.size() > 18 || digits.find_first_not_of("0123456789") != std::string::npos) return 1;
  return std::stoull(digits);
}

}  // namespace velos::transport
