#pragma once
/// Every byte a participant sends and receives over UDP, for tests that look at what travels on
/// loopback: a Fast DDS chaining transport around the UDPv4 one (ParticipantOptions::wrap_udp).
#include <cstdint>
#include <memory>
#include <mutex>
#include <string_view>
#include <vector>

#include "idl/transport/Participant.hpp"

namespace velos::test {

class WireTap {
 public:
  /// For ParticipantOptions::wrap_udp: the UDP transport, with this tap on it.
  transport::TransportWrapper wrapper();
  void add(const std::uint8_t* data, std::uint32_t size);
  /// Bytes seen so far, sent and received, in one buffer (messages end to end).
  [[nodiscard]] std::vector<std::uint8_t> bytes() const;
  [[nodiscard]] std::size_t messages() const;
  /// True if `pattern` occurs in what was seen.
  [[nodiscard]] bool contains(std::string_view pattern) const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::uint8_t> bytes_;
  std::size_t messages_{0};
};

}  // namespace velos::test
