#include "render/scene/Camera.hpp"

#include <cmath>
#include <stdexcept>

namespace velos::render {

namespace {

double radians(double deg) { return deg * M_PI / 180.0; }

/// Distance at which a sphere of `radius` fills a perspective view of `fov_deg` (vertical) and
/// `aspect`.
double fitting_distance(double radius, double fov_deg, double aspect) {
  const double half_v = radians(fov_deg) / 2;
  const double half_h = std::atan(std::tan(half_v) * aspect);
  return radius / std::sin(std::min(half_v, half_h));
}

}  // namespace

Camera::Camera(const std::string& name, const scene::Scene& scene) : name_(name) {
  auto decks = [&] {
    std::string ids;
    for (const auto& d : scene.geometry.decks) ids += (ids.empty() ? "" : ", ") + std::to_string(d.id);
    return ids;
  };
  if (name == "overview") kind_ = Kind::Overview;
  else if (name == "ship") kind_ = Kind::Ship;
  else if (name == "top" || name.rfind("top:", 0) == 0) {
    kind_ = Kind::Top;
    if (name.size() > 4) {
      const std::string id = name.substr(4);
      for (const auto& d : scene.geometry.decks)
        if (std::to_string(d.id) == id) deck_ = d.id;
      if (!deck_) throw std::invalid_argument("camera " + name + ": no deck " + id + " (decks: " + decks() + ")");
    }
  } else if (name.rfind("follow:", 0) == 0 && name.size() > 7) {
    kind_ = Kind::Follow;
    follow_ = name.substr(7);
    if (follow_.find_first_not_of("0123456789") == std::string::npos) {
      if (follow_.size() > 9) throw std::invalid_argument("camera " + name + ": no agent id that large");
      follow_id_ = static_cast<std::uint32_t>(std::stoul(follow_));
    }
  } else {
    for (const auto& c : scene.cameras)
      if (c.name == name) {
        kind_ = Kind::Declared;
        declared_ = c;
        return;
      }
    std::string names = "overview, top, top:DECK, ship, follow:NAME";
    for (const auto& c : scene.cameras) names += ", " + c.name;
    throw std::invalid_argument("no camera '" + name + "' (cameras: " + names + ")");
  }
}

CameraPose Camera::pose(const DeckModel& model, const ViewState& state, double aspect) {
  const Eigen::AlignedBox3d& b = model.bounds;
  const Vec3 centre = b.center();
  const double radius = std::max(b.diagonal().norm() / 2, 2.0);
  CameraPose p;
  switch (kind_) {
    case Kind::Overview: {
      // From aft, on the starboard quarter, 35 degrees above the deck: the whole ship in view.
      p.fov_deg = 40.0;
      const double d = fitting_distance(radius, p.fov_deg, aspect);
      const double az = radians(-135.0), el = radians(35.0);
      p.target = centre;
      p.eye = centre + d * Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      return p;
    }
    case Kind::Top: {
      // A plan as drawn on a general arrangement: ship-fixed, bow up the picture. `top` sees
      // every deck from above; `top:DECK` is cut just above the heads on that deck, so the decks
      // above it (behind the camera) are not drawn and its walls show in section.
      p.ship_fixed = true;
      p.orthographic = true;
      const double half_x = b.sizes().x() / 2 * 1.06, half_y = b.sizes().y() / 2 * 1.06;
      p.half_height = std::max(half_x, half_y / aspect);
      const double eye_z = deck_ ? model.deck_z.at(*deck_) + model.body_height + 0.2 : b.max().z() + 50.0;
      p.target = Vec3(centre.x(), centre.y(), eye_z - 60.0);
      p.eye = Vec3(centre.x(), centre.y(), eye_z);
      p.up = Vec3::UnitX();
      return p;
    }
    case Kind::Ship: {
      // Fixed to the ship, behind and above the stern, looking forward along the centreline.
      p.ship_fixed = true;
      p.fov_deg = 50.0;
      const double len = b.sizes().x();
      p.eye = Vec3(b.min().x() - 0.55 * len, 0.0, b.max().z() + 0.35 * len);
      p.target = Vec3(centre.x() + 0.1 * len, 0.0, b.min().z());
      return p;
    }
    case Kind::Declared:
      p.eye = declared_.position;
      p.target = declared_.target;
      p.fov_deg = declared_.fov_deg;
      p.ship_fixed = declared_.ship_fixed;
      return p;
    case Kind::Follow: {
      const Body* who = nullptr;
      for (const auto& l : state.labels)
        if (l.text == follow_)
          for (const auto& body : state.bodies)
            if (body.id == l.agent) who = &body;
      if (!who && follow_id_)
        for (const auto& body : state.bodies)
          if (body.id == *follow_id_) who = &body;
      if (!who) {
        // Not (yet) in the session: the last place it was seen, else the overview.
        if (last_follow_) return *last_follow_;
        Camera overview("overview", scene::Scene{});
        return overview.pose(model, state, aspect);
      }
      // At its eyes (just in front of its own body), facing where it walks: what its participant
      // sees, the ship's deck steady and the horizon tilting.
      // A person standing still faces where it last walked, not east.
      if (who->speed > 0.05 || !follow_heading_) follow_heading_ = who->heading;
      const Vec2 dir(std::cos(*follow_heading_), std::sin(*follow_heading_));
      const double floor = model.floor_z(who->deck, who->at);
      p.ship_fixed = true;
      p.fov_deg = 70.0;
      const Vec2 eye = who->at + (model.body_radius + 0.05) * dir;
      const Vec2 ahead = who->at + 6.0 * dir;
      p.eye = Vec3(eye.x(), eye.y(), floor + 1.65);
      p.target = Vec3(ahead.x(), ahead.y(), floor + 1.2);
      last_follow_ = p;
      return p;
    }
  }
  return p;
}

}  // namespace velos::render
