// A designer clicks Pause: the session says paused and the frames stop advancing; Resume starts
// them again.
import assert from 'node:assert/strict';
import { runWebTest, stateOf, waitForPage } from './support/session.mjs';
import { sleep } from './support/wait.mjs';

await runWebTest('designer_pause', async (s) => {
  const page = await s.open({ role: 'designer' });
  await waitForPage(page, 'the session to run', () => window.velos.state.session?.status === 'running', 10000);

  await page.click('#pause');
  await waitForPage(page, 'the session to pause', () => window.velos.state.session?.status === 'paused', 10000);
  await sleep(300); // a frame already on its way when the pause took effect
  const a = (await stateOf(page)).lastFrame.tick;
  await sleep(1000);
  const b = (await stateOf(page)).lastFrame.tick;
  assert.equal(b, a, `the tick went on while paused: ${a} -> ${b}`);

  await page.click('#resume');
  await waitForPage(page, 'the session to run again', () => window.velos.state.session?.status === 'running', 10000);
  await waitForPage(page, 'the tick to advance', (t) => window.velos.state.lastFrame.tick > t + 5, 10000, b);

  await s.stopServer();
  const kinds = s.query("SELECT kind FROM events WHERE kind IN ('paused', 'resumed') ORDER BY seq").map((r) => r.kind);
  assert.deepEqual(kinds, ['paused', 'resumed']);
});
