#pragma once
/// What a scene needs built before it can run, shared by all its runs: the decks' navigation, the
/// demographics table, and the ship's motion record.
#include <memory>
#include <optional>

#include "common/crowd/Demographics.hpp"
#include "common/nav/DeckNavigation.hpp"
#include "common/scene/Scene.hpp"
#include "common/ship/MotionSource.hpp"

namespace velos::scene {

struct World {
  std::unique_ptr<nav::DeckNavigation> navigation;
  std::optional<crowd::Demographics> demographics;
  /// The whole motion record of P (null for still water), and the span of its times a run may
  /// start in, s: [0, latest_start].
  std::shared_ptr<const ship::MotionSource> motion;
  double latest_start{0.0};
  /// Share of the wave variance outside the RAO table's frequencies (RAO sources), 0..1.
  double variance_outside_rao{0.0};
};

/// Builds the world of `scene`: each deck's navigation mesh (from the cache beside its mesh,
/// `MESH.KEY.navmesh`, KEY the hash of what it is built from, when the cache matches; else built and cached there, if writable), the wall
/// fields, the demographics and the motion record (a sea state is synthesised once, for
/// `record_duration` s at the scene's dt). Then checks what needs them, with located errors:
/// every point and start on its deck's walkable area, every target reachable from its start, a
/// motion record long enough for the scene's duration.
///
/// The navigation is not thread-safe (its Detour queries keep state): a thread running runs of
/// its own needs a world of its own. `share` (if given, a world of the same scene) lends its
/// motion record and demographics, so that only the navigation is built again.
///
/// `doors_may_open`: a target behind a door closed at the start is reachable, because someone
/// may open it (a crew member in a live session); without, it is an error (a batch run has
/// nobody to open it).
World build_world(const Scene& scene, const World* share = nullptr, bool doors_may_open = false);

/// Builds only the decks' navigation of `scene` (from the navmesh cache when it matches): for a
/// session whose geometry changes while it runs (an area blocked as if by a closed door).
std::unique_ptr<nav::DeckNavigation> build_navigation(const Scene& scene);

/// Builds (again) only the ship's motion record of `scene` into `world`: for a session whose sea
/// state changes while it runs. The record of an RAO scene is synthesised (a few tenths of a s).
void build_motion(const Scene& scene, World& world);

}  // namespace velos::scene
