// The page's own logic without a browser: a frame built byte by byte as docs/web-protocol.md lays
// it out decodes to what was put in; bodies take the capture's colours in its order of precedence;
// the server's blocked-area detail reads back as a rectangle.
import assert from 'node:assert/strict';
import { decodeFrame, indexOfAgent, message, FRAME_MAGIC, Status, Flag } from '../../client/web/src/protocol.js';
import { bodyColour } from '../../client/web/src/bodies.js';
import { blockedAreaOf } from '../../client/web/src/areas.js';

function frameBytes(agents, { tick = 1234567, simTime = 61.73, originX = -5, originY = 0, quantum = 0.01 } = {}) {
  const b = new DataView(new ArrayBuffer(48 + 12 * agents.length));
  b.setUint32(0, FRAME_MAGIC, true);
  b.setUint32(4, agents.length, true);
  b.setFloat64(8, tick, true);
  b.setFloat64(16, simTime, true);
  b.setFloat64(24, 98765.5, true);
  b.setFloat32(32, originX, true);
  b.setFloat32(36, originY, true);
  b.setFloat32(40, quantum, true);
  agents.forEach((a, i) => {
    const o = 48 + 12 * i;
    b.setUint32(o, a.id, true);
    b.setInt16(o + 4, Math.round((a.x - originX) / quantum), true);
    b.setInt16(o + 6, Math.round((a.y - originY) / quantum), true);
    b.setUint8(o + 8, a.deck);
    b.setUint8(o + 9, a.status);
    b.setUint8(o + 10, a.flags);
    b.setUint8(o + 11, a.heading);
  });
  return b.buffer;
}

let passed = 0;
let failed = 0;
function check(name, body) {
  try {
    body();
    passed += 1;
    console.log(`ok ${name}`);
  } catch (e) {
    failed += 1;
    console.error(`FAIL ${name}: ${e.stack ?? e}`);
  }
}

check('a frame decodes to what was put in', () => {
  const agents = [
    { id: 0, x: -17.0, y: 4.4, deck: 0, status: Status.MOVING, flags: 0, heading: 64 },
    { id: 16, x: 6.0, y: 6.0, deck: 0, status: Status.WAITING, flags: Flag.AVATAR | Flag.CREW, heading: 0 },
    { id: 70000, x: 300.0, y: -300.0, deck: 2, status: Status.REMOVED, flags: Flag.STAIR, heading: 255 },
  ];
  const f = decodeFrame(frameBytes(agents));
  assert.equal(f.count, 3);
  assert.equal(f.tick, 1234567);
  assert.equal(f.simTime, 61.73);
  assert.equal(f.serverMs, 98765.5);
  agents.forEach((a, i) => {
    assert.equal(f.id[i], a.id);
    assert.ok(Math.abs(f.x[i] - a.x) < 0.006, `x of ${a.id}: ${f.x[i]}`);
    assert.ok(Math.abs(f.y[i] - a.y) < 0.006, `y of ${a.id}: ${f.y[i]}`);
    assert.equal(f.deck[i], a.deck);
    assert.equal(f.status[i], a.status);
    assert.equal(f.flags[i], a.flags);
    assert.ok(Math.abs(f.heading[i] - (a.heading / 256) * 2 * Math.PI) < 1e-6);
  });
  assert.equal(indexOfAgent(f, 16), 1);
  assert.equal(indexOfAgent(f, 5), -1);
});

check('what is not a frame is refused', () => {
  assert.equal(decodeFrame(new ArrayBuffer(20)), null);
  const wrongMagic = frameBytes([]);
  new DataView(wrongMagic).setUint32(0, 0x12345678, true);
  assert.equal(decodeFrame(wrongMagic), null);
  const short = frameBytes([{ id: 1, x: 0, y: 0, deck: 0, status: 0, flags: 0, heading: 0 }]).slice(0, 50);
  assert.equal(decodeFrame(short), null);
});

check('outgoing messages have the protocol fields', () => {
  assert.deepEqual(message.move(1.2, 0), { type: 'move', vx: 1.2, vy: 0 });
  assert.deepEqual(message.go(3, -4), { type: 'go', x: 3, y: -4 });
  assert.deepEqual(message.crew('open_door', { name: 'D3' }), { type: 'crew', action: 'open_door', name: 'D3' });
  assert.deepEqual(message.control('step', { count: 1 }), { type: 'control', kind: 'step', count: 1 });
  assert.deepEqual(message.replay('seek', { t: 12.5 }), { type: 'replay', action: 'seek', t: 12.5 });
  assert.deepEqual(message.replay('pause'), { type: 'replay', action: 'pause' });
});

check('body colours follow the capture', () => {
  const palette = {
    avatar: 'avatar', waiting: 'waiting', interrupted: 'interrupted', arrived: 'arrived',
    groups: ['g0', 'g1', 'g2'],
  };
  assert.equal(bodyColour(palette, Status.INTERRUPTED, Flag.AVATAR, 1), 'avatar');
  assert.equal(bodyColour(palette, Status.WAITING, 0, 1), 'waiting');
  assert.equal(bodyColour(palette, Status.INTERRUPTED, 0, 1), 'interrupted');
  assert.equal(bodyColour(palette, Status.ARRIVED, 0, 1), 'arrived');
  assert.equal(bodyColour(palette, Status.MOVING, 0, 1), 'g1');
  assert.equal(bodyColour(palette, Status.RESPONDING, 0, 4), 'g1');
  assert.equal(bodyColour(palette, Status.MOVING, 0, undefined), 'g0');
});

check('a blocked area reads back from the server\'s detail', () => {
  assert.deepEqual(blockedAreaOf('2.5 -1 to -3 4 on deck 5'), { min: [-3, -1], max: [2.5, 4], deck: 5 });
  assert.equal(blockedAreaOf('somewhere'), null);
});

console.log(`${passed} passed, ${failed} failed`);
process.exitCode = failed ? 1 : 0;
