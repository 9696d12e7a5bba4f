// An observer tries to pause the session: the gateway refuses it and the session runs on.
import assert from 'node:assert/strict';
import { runWebTest, stateOf, waitForPage } from './support/session.mjs';

await runWebTest('observer_refused', async (s) => {
  const page = await s.open({ role: 'observer' });
  const welcome = (await stateOf(page)).welcome;
  assert.equal(welcome.role, 'observer');
  assert.ok(!welcome.may.includes('control'), `an observer may send ${welcome.may}`);
  assert.equal(await page.$('#pause'), null, 'an observer has a Pause button');

  await page.evaluate(() => window.velos.send({ type: 'control', kind: 'pause' }));
  const refused = await waitForPage(page, 'a refusal', () => window.velos.state.refused[0], 5000);
  assert.equal(refused.request, 'control');
  assert.ok(refused.why, 'a refusal without a reason');

  const before = (await stateOf(page)).lastFrame.tick;
  await waitForPage(page, 'the session to run on', (t) => window.velos.state.lastFrame.tick > t + 10, 5000, before);
  const state = await stateOf(page);
  assert.equal(state.connected, true, 'the refusal closed the connection');
  assert.equal(state.session.status, 'running');

  await s.stopServer();
  const paused = s.query("SELECT seq FROM events WHERE kind = 'paused'");
  assert.equal(paused.length, 0, 'the recording has a pause');
  const controls = s.query("SELECT summary FROM inputs WHERE topic = 'velos/control'");
  assert.equal(controls.length, 0, `an observer's control reached the server: ${JSON.stringify(controls)}`);
});
