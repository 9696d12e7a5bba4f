#include <string>

#include "client/script/Script.hpp"
#include "common/scene/SceneError.hpp"
#include "tests/fuzz/FuzzBodies.hpp"

namespace velos::fuzz {

void client_script(const std::uint8_t* data, std::size_t size) {
  try {
    const auto script = client::script::parse_script(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
    for (const auto& step : script.steps)
      if (step.condition) (void)client::script::to_string(*step.condition);
  } catch (const scene::InputError&) {
  }
}

}  // namespace velos::fuzz
