#pragma once
/// A scene file of a large open deck for session tests and benchmarks of many people: four times
/// as long as it is wide, everyone starting in its aft half (1 person per m^2) and walking slowly to
/// its forward end, so that nobody arrives within minutes.
#include <cstddef>
#include <filesystem>

namespace velos::test {

/// Writes `dir`/scene.yaml and its deck mesh for `people` at `rate` ticks per s; the scene file.
std::filesystem::path write_open_deck_scene(const std::filesystem::path& dir, std::size_t people, double rate);

}  // namespace velos::test
