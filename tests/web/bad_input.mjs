// Bad input from a browser closes that connection with the protocol's code and reason, and
// nothing else: another page still gets advancing frames and the server runs on.
import assert from 'node:assert/strict';
import { runWebTest, stateOf, waitForPage } from './support/session.mjs';

// Opens a WebSocket with `token`, waits for the welcome, sends what `kind` says, and returns how
// the gateway closed it (or 'not closed').
async function attack(page, token, kind) {
  return page.evaluate(
    async ({ token, kind }) => {
      const socket = new WebSocket(`ws://${location.host}/ws?token=${token}`);
      socket.binaryType = 'arraybuffer';
      const closed = new Promise((resolve) => (socket.onclose = (e) => resolve({ code: e.code, reason: e.reason })));
      const welcomed = new Promise((resolve) => {
        socket.onmessage = (e) => {
          if (typeof e.data === 'string' && JSON.parse(e.data).type === 'welcome') resolve(true);
        };
      });
      const first = await Promise.race([welcomed, closed, new Promise((r) => setTimeout(() => r('no welcome'), 5000))]);
      if (first !== true) return { code: null, reason: `before sending: ${JSON.stringify(first)}` };
      if (kind === 'malformed') socket.send('{"type": "ping", "t": ');
      if (kind === 'binary') socket.send(new Uint8Array([1, 2, 3, 4]).buffer);
      if (kind === 'big') socket.send(JSON.stringify({ type: 'ping', t: 1, pad: 'x'.repeat(64 * 1024) }));
      if (kind === 'flood') for (let i = 0; i < 500; ++i) socket.send(JSON.stringify({ type: 'ping', t: i }));
      return Promise.race([closed, new Promise((r) => setTimeout(() => r({ code: null, reason: 'not closed after 10 s' }), 10000))]);
    },
    { token, kind },
  );
}

const CASES = [
  { kind: 'malformed', code: 1007, reason: 'malformed:' },
  { kind: 'binary', code: 1003, reason: 'binary messages are not accepted' },
  { kind: 'big', code: 1009, reason: '' }, // no reason: the WebSocket library closes at once
  { kind: 'flood', code: 1008, reason: 'flooding:' },
];

await runWebTest('bad_input', async (s) => {
  const watcher = await s.open({ role: 'observer' });
  const attacker = await s.open({ role: 'crew', waitForFrames: false });
  // Every case runs, so that one failure does not hide the others; the test fails at the end.
  const wrong = [];
  for (const c of CASES) {
    const closed = await attack(attacker, s.tokens.crew, c.kind);
    console.log(`${c.kind}: closed ${closed.code} "${closed.reason}" (expected ${c.code} "${c.reason}...")`);
    if (closed.code !== c.code || !closed.reason?.startsWith(c.reason))
      wrong.push(`${c.kind}: closed ${closed.code} "${closed.reason}", expected ${c.code} with a reason starting "${c.reason}"`);

    const tick = (await stateOf(watcher)).lastReceived.tick;
    await waitForPage(watcher, `frames to go on after ${c.kind}`, (t) => window.velos.state.lastReceived.tick > t + 3, 5000, tick);
    assert.ok(s.server.alive, `the server died after ${c.kind}`);
    assert.ok(s.gateway.alive, `the gateway died after ${c.kind}`);
  }
  assert.deepEqual(wrong, [], 'connections closed otherwise than docs/web-protocol.md says');
  const watching = await stateOf(watcher);
  assert.equal(watching.connected, true, 'the other page was disconnected');
  assert.equal(watching.closed, null);
});
