// What the page knows of the session, in one plain object. The browser tests read it through
// window.velos (read-only by agreement), so its field names are part of the tests' contract.

export function createState() {
  return {
    httpStatus: null, // of /api/scene: 401 for a wrong token
    decksLoaded: false,
    gpu: '', // the renderer's name
    connected: false,
    closed: null, // {code, reason} once the WebSocket has closed
    welcome: null,
    participant: null,
    avatar: null, // agent id; -1 for an observer
    joinFailed: null,
    session: null,
    ship: null,
    groups: null,
    frames: 0, // agent frames drawn
    framesReceived: 0,
    rendered: 0, // pictures rendered
    lastFrame: null, // {tick, count} of the newest frame drawn
    lastReceived: null, // {tick, count} of the newest frame received
    events: [],
    refused: [],
    pongs: [],
    avatarPosition: null, // {x, y}, ship frame
    fps: 0, // pictures rendered per second
    frameFps: 0, // agent frames drawn per second
    doorsOpen: {}, // door name -> bool
    miiCount: 0,
    replaySeeks: 0, // replay_seek messages seen
  };
}

/// The newest frame as a list of agents, for tests and the HUD.
export function agentsOf(frame) {
  const out = [];
  if (!frame) return out;
  for (let i = 0; i < frame.count; ++i)
    out.push({
      id: frame.id[i],
      x: frame.x[i],
      y: frame.y[i],
      deck: frame.deck[i],
      status: frame.status[i],
      flags: frame.flags[i],
      heading: frame.heading[i],
    });
  return out;
}
