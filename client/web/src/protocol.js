// The wire to velos-gateway (docs/web-protocol.md): agent frames in, JSON messages out.

export const FRAME_MAGIC = 0x31524656; // "VFR1"
const HEADER_BYTES = 48;
const AGENT_BYTES = 12;

export const Status = Object.freeze({
  WAITING: 0,
  RESPONDING: 1,
  MOVING: 2,
  INTERRUPTED: 3,
  ARRIVED: 4,
  REMOVED: 5,
});

export const Flag = Object.freeze({ AVATAR: 1, CREW: 2, STAIR: 4 });

/// One whole tick of agents, decoded into columns; null when the bytes are not a frame.
export function decodeFrame(buffer) {
  if (!(buffer instanceof ArrayBuffer) || buffer.byteLength < HEADER_BYTES) return null;
  const v = new DataView(buffer);
  if (v.getUint32(0, true) !== FRAME_MAGIC) return null;
  const count = v.getUint32(4, true);
  if (buffer.byteLength < HEADER_BYTES + count * AGENT_BYTES) return null;
  const originX = v.getFloat32(32, true);
  const originY = v.getFloat32(36, true);
  const quantum = v.getFloat32(40, true);
  const frame = {
    count,
    tick: v.getFloat64(8, true),
    simTime: v.getFloat64(16, true),
    serverMs: v.getFloat64(24, true), // the server host's monotonic clock: for latency only
    id: new Uint32Array(count),
    x: new Float32Array(count),
    y: new Float32Array(count),
    deck: new Uint8Array(count),
    status: new Uint8Array(count),
    flags: new Uint8Array(count),
    heading: new Float32Array(count), // rad from +x towards +y
  };
  for (let i = 0, o = HEADER_BYTES; i < count; ++i, o += AGENT_BYTES) {
    frame.id[i] = v.getUint32(o, true);
    frame.x[i] = originX + v.getInt16(o + 4, true) * quantum;
    frame.y[i] = originY + v.getInt16(o + 6, true) * quantum;
    frame.deck[i] = v.getUint8(o + 8);
    frame.status[i] = v.getUint8(o + 9);
    frame.flags[i] = v.getUint8(o + 10);
    frame.heading[i] = (v.getUint8(o + 11) / 256) * 2 * Math.PI;
  }
  return frame;
}

/// The index of agent `id` in `frame`, or -1.
export function indexOfAgent(frame, id) {
  if (!frame || id < 0) return -1;
  for (let i = 0; i < frame.count; ++i) if (frame.id[i] === id) return i;
  return -1;
}

/// What the browser sends, one builder per message type.
export const message = {
  move: (vx, vy) => ({ type: 'move', vx, vy }),
  go: (x, y) => ({ type: 'go', x, y }),
  crew: (action, fields = {}) => ({ type: 'crew', action, ...fields }),
  control: (kind, fields = {}) => ({ type: 'control', kind, ...fields }),
  ping: (t) => ({ type: 'ping', t }),
  replay: (action, fields = {}) => ({ type: 'replay', action, ...fields }),
  hazard: (zone, state, fields = {}) => ({ type: 'hazard', zone, state, ...fields }),
};
