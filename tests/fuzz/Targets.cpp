#include "tests/fuzz/FuzzBodies.hpp"

namespace velos::fuzz {

const std::vector<Target>& targets() {
  static const std::vector<Target> all{
      {"scene", scene_file},       {"motion", motion_history}, {"rao", rao_table},
      {"wamit", wamit4},           {"accelerometer", accelerometer}, {"recording", recording},
      {"script", client_script},   {"server_input", server_input},
  };
  return all;
}

}  // namespace velos::fuzz
