// A recording served by the gateway (--recording): the page shows a timeline; it plays from 0,
// pauses, seeks forward and back (a seek back replays the events up to there only), and a live
// input is refused.
import assert from 'node:assert/strict';
import { runWebTest, stateOf, waitForPage } from './support/session.mjs';
import { sleep } from './support/wait.mjs';

const simTime = async (page) => (await stateOf(page)).session?.sim_time;

async function seek(page, t) {
  await page.$eval('#replay-time', (range, t) => {
    range.value = String(t);
    range.dispatchEvent(new Event('change'));
  }, t);
}

await runWebTest('replay', async (s) => {
  const page = await s.open({ role: 'observer', camera: 'top', waitForJoin: false });
  const welcome = (await stateOf(page)).welcome;
  assert.equal(welcome.replay, true);
  assert.ok(welcome.duration > 170 && welcome.duration < 190, `duration ${welcome.duration}, expected the scene's 180 s`);
  assert.ok(await page.$('#replay-time'), 'no timeline');

  const t0 = await simTime(page);
  await waitForPage(page, 'the replay to play', (t) => window.velos.state.session?.sim_time > t + 0.5, 5000, t0);

  await page.click('#replay-pause');
  await sleep(500); // what was already on its way
  const paused = await simTime(page);
  await sleep(700);
  assert.equal(await simTime(page), paused, 'the replay went on while paused');

  await seek(page, 120);
  await waitForPage(page, 'the seek to 120 s', () => Math.abs(window.velos.state.session?.sim_time - 120) < 1, 5000);

  await seek(page, 10);
  await waitForPage(page, 'the seek back to 10 s', () => Math.abs(window.velos.state.session?.sim_time - 10) < 1 && window.velos.state.replaySeeks > 0, 5000);
  await sleep(300);
  const back = await stateOf(page);
  const later = back.events.filter((e) => e.sim_time > back.session.sim_time + 0.5);
  assert.deepEqual(later, [], 'events from after the seek point are still shown');

  await page.evaluate(() => window.velos.send({ type: 'move', vx: 1, vy: 0 }));
  const refused = await waitForPage(page, 'a live input to be refused', () => window.velos.state.refused[0], 5000);
  assert.equal(refused.request, 'move');
}, { replay: true });
