#include <exception>

#include "server/recorder/SessionRecording.hpp"
#include "tests/fuzz/FuzzBodies.hpp"
#include "tests/fuzz/TempInput.hpp"

namespace velos::fuzz {

// Everything a replay and a report read of a recording.
void recording(const std::uint8_t* data, std::size_t size) {
  try {
    const server::SessionReader reader(write_input("recording.sqlite", data, size));
    (void)reader.inputs();
    const auto ticks = reader.frame_ticks();
    if (!ticks.empty()) (void)reader.frame(ticks.front().first, ticks.front().second);
    (void)reader.events();
    (void)reader.ships();
  } catch (const std::exception&) {
  }
}

}  // namespace velos::fuzz
