#pragma once
/// The words for the wire's enumerations, for messages, logs and files: one place for server and
/// clients.
#include <velos.h>

namespace velos::transport {

inline const char* role_name(Role r) {
  switch (r) {
    case Role::ROLE_OBSERVER: return "observer";
    case Role::ROLE_DESIGNER: return "designer";
    case Role::ROLE_CREW: return "crew";
    case Role::ROLE_PASSENGER: return "passenger";
  }
  return "unknown";
}

/// "waiting", "running", "paused", "finished".
inline const char* session_status_name(SessionStatus s) {
  switch (s) {
    case SessionStatus::SESSION_WAITING: return "waiting";
    case SessionStatus::SESSION_RUNNING: return "running";
    case SessionStatus::SESSION_PAUSED: return "paused";
    case SessionStatus::SESSION_FINISHED: return "finished";
  }
  return "unknown";
}

/// "door_opened", "mii_started", ...: the kind without EVENT_, in lower case (recordings, the web page).
inline const char* event_kind_name(EventKind k) {
  switch (k) {
    case EventKind::EVENT_STARTED: return "started";
    case EventKind::EVENT_ARRIVED: return "arrived";
    case EventKind::EVENT_MII_STARTED: return "mii_started";
    case EventKind::EVENT_MII_ENDED: return "mii_ended";
    case EventKind::EVENT_NO_ROUTE: return "no_route";
    case EventKind::EVENT_DOOR_OPENED: return "door_opened";
    case EventKind::EVENT_DOOR_CLOSED: return "door_closed";
    case EventKind::EVENT_AREA_BLOCKED: return "area_blocked";
    case EventKind::EVENT_AREA_UNBLOCKED: return "area_unblocked";
    case EventKind::EVENT_GROUP_GUIDED: return "group_guided";
    case EventKind::EVENT_ALARM: return "alarm";
    case EventKind::EVENT_JOINED: return "joined";
    case EventKind::EVENT_LEFT: return "left";
    case EventKind::EVENT_REJECTED: return "rejected";
    case EventKind::EVENT_SESSION_STARTED: return "session_started";
    case EventKind::EVENT_PAUSED: return "paused";
    case EventKind::EVENT_RESUMED: return "resumed";
    case EventKind::EVENT_SPEED_CHANGED: return "speed_changed";
    case EventKind::EVENT_RESET: return "reset";
    case EventKind::EVENT_SEA_STATE_CHANGED: return "sea_state_changed";
    case EventKind::EVENT_FINISHED: return "finished";
    case EventKind::EVENT_REROUTED: return "rerouted";
    case EventKind::EVENT_CUT_OFF: return "cut_off";
    case EventKind::EVENT_HAZARD_CHANGED: return "hazard_changed";
  }
  return "unknown";
}

}  // namespace velos::transport
