#pragma once
/// An input the server's intake refused, and why: what becomes an EVENT_REJECTED.
#include <cstdint>
#include <string>

namespace velos::server {

struct Rejection {
  std::uint32_t participant;
  std::string client, topic, why;
};

}  // namespace velos::server
