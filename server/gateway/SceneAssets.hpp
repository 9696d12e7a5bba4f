#pragma once
/// What the page draws that does not change while a session runs, made once from the session's
/// scene file: the scene as JSON, the decks as GLB, and how frames are quantised.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/scene/Scene.hpp"
#include "server/gateway/BrowserMessages.hpp"

namespace velos::gateway {

struct SceneAssets {
  scene::Scene scene;
  std::string scene_json;  ///< /api/scene
  std::string decks_glb;   ///< /api/decks.glb
  Quantiser quantiser;
  std::map<std::uint16_t, std::uint8_t> deck_index;  ///< deck id -> index in the scene's decks
};

/// Loads `scene_file` with `case_name` applied. Throws scene::InputError as the simulation would.
SceneAssets make_scene_assets(const std::filesystem::path& scene_file, const std::string& case_name);

/// The population (colour) index of each agent of a run of `scene` from `seed`, by agent id: the
/// wire does not carry it, and a run's start is deterministic, so it is made here as the server
/// made it. Empty (one colour for all) if the populations cannot be made.
std::vector<std::uint16_t> agent_groups(const scene::Scene& scene, std::uint64_t seed);

}  // namespace velos::gateway
