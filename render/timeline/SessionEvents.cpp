#include "render/timeline/SessionEvents.hpp"

#include <algorithm>
#include <cstdio>

namespace velos::render {

std::optional<BlockedArea> blocked_area_of(const std::string& detail) {
  double x0, y0, x1, y1;
  unsigned deck;
  if (std::sscanf(detail.c_str(), "%lf %lf to %lf %lf on deck %u", &x0, &y0, &x1, &y1, &deck) != 5) return std::nullopt;
  return BlockedArea{static_cast<std::uint16_t>(deck), Vec2(std::min(x0, x1), std::min(y0, y1)), Vec2(std::max(x0, x1), std::max(y0, y1))};
}

bool apply_event(Timeline& tl, const Event& e, double t) {
  switch (e.kind()) {
    case EventKind::EVENT_MII_STARTED: tl.mii(t); return true;
    case EventKind::EVENT_DOOR_OPENED: tl.door(t, e.subject(), true); return true;
    case EventKind::EVENT_DOOR_CLOSED: tl.door(t, e.subject(), false); return true;
    case EventKind::EVENT_HAZARD_CHANGED:  // a hazard zone is drawn as a door: closed while impassable
      tl.door(t, e.subject(), e.detail().rfind("impassable", 0) != 0);
      return true;
    case EventKind::EVENT_AREA_BLOCKED:
      if (auto a = blocked_area_of(e.detail())) tl.block(t, *a, e.subject(), true);
      return true;
    case EventKind::EVENT_AREA_UNBLOCKED: tl.block(t, {}, e.subject(), false); return true;
    case EventKind::EVENT_JOINED:
      if (e.agent() >= 0) tl.name(t, static_cast<std::uint32_t>(e.agent()), e.detail());
      return true;
    case EventKind::EVENT_LEFT:
      if (e.agent() >= 0) tl.unname(t, static_cast<std::uint32_t>(e.agent()));
      return true;
    default: return false;
  }
}

}  // namespace velos::render
