#include <filesystem>
#include <system_error>

#include "common/scene/SceneError.hpp"
#include "common/scene/SceneLoader.hpp"
#include "tests/fuzz/FuzzBodies.hpp"
#include "tests/fuzz/TempInput.hpp"

namespace velos::fuzz {

namespace fs = std::filesystem;

namespace {

// The input is TMP/scene/scene.yaml beside links to the shipped scenes' folders, so that the
// files a scene names as the shipped ones do (../data/..., ../ropax-deck5/deck5.obj) exist and
// the fuzzer gets past them to what follows.
const fs::path& scene_dir() {
  static const fs::path dir = [] {
    const fs::path d = temp_dir() / "scene";
    fs::create_directories(d);
    for (const char* shipped : {"data", "rao", "ropax-deck5"}) {
      std::error_code already_there;
      fs::create_directory_symlink(fs::path(VELOS_SOURCE_DIR) / "scenes" / shipped, temp_dir() / shipped, already_there);
    }
    return d;
  }();
  return dir;
}

}  // namespace

void scene_file(const std::uint8_t* data, std::size_t size) {
  const fs::path dir = scene_dir();
  write_input("scene/scene.yaml", data, size);
  try {
    (void)scene::load_scene(dir);
  } catch (const scene::InputError&) {
  }
}

}  // namespace velos::fuzz
