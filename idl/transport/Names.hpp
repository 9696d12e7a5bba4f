#pragma once
/// The words for the wire's enumerations, for messages, logs and files: one place for server and
/// clients.
#include <velos.h>

namespace velos::transport {

inline const char* role_name(Role r) {
  switch (r) {
    case Role::ROLE_OBSERVER: return "observer";
    case Role::ROLE_DESIGNER: return "designer";
    case Role::ROLE_CREW: return "crew";
    case Role::ROLE_PASSENGER: return "passenger";
  }
  return "unknown";
}

}  // namespace velos::transport
