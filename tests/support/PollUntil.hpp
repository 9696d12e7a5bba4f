#pragma once
/// Polls a session client until a condition holds, with a bound (tests never sleep a fixed time).
#include <chrono>

#include "client/session/SessionClient.hpp"
#include "idl/transport/Participant.hpp"

namespace velos::test {

/// Polls `c` until `done()` or `timeout`; true if it held.
template <typename Done>
bool poll_until(client::SessionClient& c, Done done, std::chrono::milliseconds timeout) {
  return transport::wait_until([&] {
    c.poll();
    return done();
  }, timeout);
}

}  // namespace velos::test
