#pragma once
/// What a session's events change on a timeline (doors, blocked areas, avatars' names, MIIs),
/// for the recording's reader and the live capture alike.
#include <optional>
#include <string>

#include <velosPubSubTypes.h>

#include "render/timeline/Timeline.hpp"

namespace velos::render {

/// "X0 Y0 to X1 Y1 on deck D", as the session host details a blocked area's event.
std::optional<BlockedArea> blocked_area_of(const std::string& detail);

/// Applies `e` to `timeline` at timeline time `t`. Resets and the session's end are the caller's
/// (they move its clock); returns false for them and for events that change nothing drawn.
bool apply_event(Timeline& timeline, const Event& e, double t);

}  // namespace velos::render
