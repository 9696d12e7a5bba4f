#pragma once
/// Where a picture is taken from. The built-in cameras (`overview`, `top`, `ship`, `follow:NAME`)
/// and those a scene declares (`cameras:`), resolved for each frame against the model and the
/// state, since a follow camera moves with its person and a ship-fixed one with the ship.
#include <optional>
#include <string>

#include "common/scene/Scene.hpp"
#include "render/scene/DeckModel.hpp"
#include "render/scene/ViewState.hpp"

namespace velos::render {

/// A camera for one frame: in the ship frame when `ship_fixed`, else in the world frame.
struct CameraPose {
  Vec3 eye{Vec3::Zero()}, target{Vec3::UnitX()}, up{Vec3::UnitZ()};
  double fov_deg{45.0};          ///< vertical, perspective cameras
  bool orthographic{false};
  double half_height{10.0};      ///< m, half the height of an orthographic view
  bool ship_fixed{false};
};

class Camera {
 public:
  /// `name`: overview, top, top:DECK, ship, follow:NAME (an avatar's participant name or an agent
  /// id) or a camera of `scene.cameras`. Throws std::invalid_argument listing the valid names.
  Camera(const std::string& name, const scene::Scene& scene);

  /// The pose at this frame; `aspect` = width / height.
  CameraPose pose(const DeckModel& model, const ViewState& state, double aspect);
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  enum class Kind { Overview, Top, Ship, Follow, Declared } kind_{Kind::Overview};
  std::string name_;
  std::string follow_;
  std::optional<std::uint32_t> follow_id_;  ///< when NAME is a number: also an agent id
  std::optional<std::uint16_t> deck_;
  scene::CameraSpec declared_;
  std::optional<CameraPose> last_follow_;
  std::optional<double> follow_heading_;  ///< rad: kept while the person stands still
};

}  // namespace velos::render
