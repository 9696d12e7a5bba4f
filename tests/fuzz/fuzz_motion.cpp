// libFuzzer target: motion (tests/fuzz/FuzzBodies.hpp says what it does with an input).
#include "tests/fuzz/FuzzBodies.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  velos::fuzz::motion_history(data, size);
  return 0;
}
