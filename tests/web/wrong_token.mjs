// A page with a wrong token: /api/scene answers 401, the WebSocket never opens, no frame arrives.
import assert from 'node:assert/strict';
import { runWebTest, stateOf } from './support/session.mjs';
import { sleep, waitFor } from './support/wait.mjs';

await runWebTest('wrong_token', async (s) => {
  const bad = 'not-an-invitation-0123456789';
  const page = await s.open({ token: bad, waitForFrames: false });
  await waitFor('the page to learn the HTTP status of /api/scene', async () => (await stateOf(page)).httpStatus !== null);

  // The gateway itself, asked directly from the page: 401 for the API and no WebSocket.
  const answer = await page.evaluate(async (token) => {
    const status = (await fetch(`/api/scene?token=${token}`)).status;
    const glb = (await fetch(`/api/decks.glb?token=${token}`)).status;
    const noToken = (await fetch('/api/scene')).status;
    const ws = await new Promise((resolve) => {
      const seen = { opened: false, messages: 0, binary: 0 };
      const socket = new WebSocket(`ws://${location.host}/ws?token=${token}`);
      socket.binaryType = 'arraybuffer';
      socket.onopen = () => (seen.opened = true);
      socket.onmessage = (e) => {
        seen.messages += 1;
        if (e.data instanceof ArrayBuffer) seen.binary += 1;
      };
      socket.onclose = (e) => resolve({ ...seen, code: e.code });
      setTimeout(() => resolve({ ...seen, code: 'still open after 5 s' }), 5000);
    });
    return { status, glb, noToken, ws };
  }, bad);
  assert.equal(answer.status, 401, '/api/scene with a wrong token');
  assert.equal(answer.glb, 401, '/api/decks.glb with a wrong token');
  assert.equal(answer.noToken, 401, '/api/scene without a token');
  assert.equal(answer.ws.opened, false, 'the WebSocket with a wrong token opened');
  assert.equal(answer.ws.messages, 0, 'messages arrived on a WebSocket with a wrong token');
  assert.equal(answer.ws.binary, 0, 'frames arrived on a WebSocket with a wrong token');

  await sleep(1500); // the page had time to draw frames, if any were coming
  const state = await stateOf(page);
  assert.equal(state.httpStatus, 401);
  assert.equal(state.connected, false);
  assert.equal(state.welcome, null);
  assert.equal(state.frames, 0);
  assert.equal(state.framesReceived, 0);
});
