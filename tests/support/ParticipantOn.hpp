#pragma once
/// The participant options the session tests use: a domain and a name, the default transport.
#include <cstdint>
#include <string>

#include "idl/transport/Participant.hpp"

namespace velos::test {

inline transport::ParticipantOptions on(std::uint32_t domain, const std::string& name) {
  transport::ParticipantOptions po;
  po.domain = domain;
  po.name = name;
  return po;
}

}  // namespace velos::test
