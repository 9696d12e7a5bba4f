// libFuzzer target: script (tests/fuzz/FuzzBodies.hpp says what it does with an input).
#include "tests/fuzz/FuzzBodies.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  velos::fuzz::client_script(data, size);
  return 0;
}
