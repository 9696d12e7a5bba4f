#pragma once
/// The timelines of the files VELOS writes: a run's trajectories.sqlite (velos-sim run) and a
/// session recording (velos-server --record), with the scene each names.
#include <filesystem>
#include <memory>
#include <optional>

#include "common/scene/Scene.hpp"
#include "render/timeline/Timeline.hpp"

namespace velos::render {

struct LoadedSource {
  enum class Kind { Run, Recording } kind{Kind::Run};
  scene::Scene scene;
  std::unique_ptr<Timeline> timeline;
};

/// What kind of VELOS file `file` is (by its tables), or nothing.
std::optional<LoadedSource::Kind> source_kind(const std::filesystem::path& file);

/// Reads a run or a recording. The scene is the one its meta names (with the run's case and
/// overrides), or `scene_override` if given. Throws scene::InputError for a scene that does not
/// load, std::runtime_error naming the file for anything else that is wrong with it.
LoadedSource load_source(const std::filesystem::path& file, const std::optional<std::filesystem::path>& scene_override = {});

/// The population index of a group name in `scene` (its colour), by order in the scene file; names
/// not there (a crew of a family) take indices after them in order of first appearance.
std::vector<std::uint16_t> group_indices(const scene::Scene& scene, const std::vector<std::string>& names_by_id);

}  // namespace velos::render
