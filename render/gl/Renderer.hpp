#pragma once
/// Draws a ViewState of a DeckModel from a camera, lit and shaded, into an OSMesa context: the sea
/// (world frame), the ship's geometry under the ship's motion, doors, blocked areas, and every
/// body in one instanced draw call. Then the head-up display and the avatars' names. Never touches
/// DDS: a picture is a function of (model, state, camera).
#include <memory>
#include <optional>

#include <Eigen/Core>

#include "render/gl/OffscreenContext.hpp"
#include "render/output/Image.hpp"
#include "render/scene/Camera.hpp"
#include "render/scene/DeckModel.hpp"
#include "render/scene/Palette.hpp"
#include "render/scene/ViewState.hpp"
#include "render/text/TextPainter.hpp"

namespace velos::render {

/// The ship's pose in the world: translation, then yaw, pitch, roll (x forward, y port, z up).
Eigen::Matrix4d ship_to_world(const ViewState& state);

/// `colour` as the shader lights a surface facing `normal` (world frame): what a test expects at
/// a pixel of that surface.
palette::Colour lit(const palette::Colour& colour, const Vec3& normal);

class Renderer {
 public:
  /// Uploads `model` (kept by reference: it must outlive the renderer). Throws std::runtime_error
  /// if the context or a shader cannot be made.
  Renderer(const DeckModel& model, int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// The picture of `state` seen from `pose`, with the HUD and names when `overlay`.
  Image render(const ViewState& state, const CameraPose& pose, bool overlay = true);
  /// Draws the 3D scene only, leaving it in the context (for a benchmark of the GL part alone).
  void draw(const ViewState& state, const CameraPose& pose);
  /// The pixel (x right, y down) where a ship-frame point appears in the last frame drawn, or
  /// nothing if it is behind the camera.
  [[nodiscard]] std::optional<Eigen::Vector2d> project(const Vec3& ship_point) const;

  [[nodiscard]] int width() const { return context_.width(); }
  [[nodiscard]] int height() const { return context_.height(); }
  [[nodiscard]] const OffscreenContext& context() const { return context_; }

 private:
  struct Gl;
  void overlay(Image& image, const ViewState& state);
  /// About how tall a body appears, pixels: below kNearBodyPixels the coarse body is drawn, whose
  /// facets are smaller than a pixel or two at that size.
  [[nodiscard]] double body_pixels(const CameraPose& pose) const;
  static constexpr double kNearBodyPixels = 60.0;
  /// Door `i`'s outline (a polygon hazard zone) as square tiles (low corner, side m) whose centres
  /// are inside it, about 40 across its bounds; made once per door.
  const std::vector<std::pair<Vec2, double>>& door_tiles(std::size_t i);

  OffscreenContext context_;
  const DeckModel& model_;
  std::unique_ptr<Gl> gl_;
  Eigen::Matrix4d ship_view_proj_{Eigen::Matrix4d::Identity()};
  TextPainter hud_text_;
  TextPainter label_text_;
  std::vector<std::vector<std::pair<Vec2, double>>> door_tiles_;  // by door, empty until drawn
};

}  // namespace velos::render
