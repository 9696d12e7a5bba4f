// A passenger holds W for 1.5 s with the default (follow) camera: the avatar walks towards +x,
// and the server's recording has the velocity inputs, pointing +x.
import assert from 'node:assert/strict';
import { runWebTest, stateOf, waitForPage } from './support/session.mjs';
import { sleep, waitFor } from './support/wait.mjs';

await runWebTest('passenger_walks', async (s) => {
  const page = await s.open({ role: 'passenger' });
  await waitForPage(page, 'the avatar to appear', () => window.velos.state.avatar >= 0 && window.velos.state.avatarPosition, 15000);
  const joined = await stateOf(page);
  assert.ok(joined.participant !== null && joined.participant !== undefined, 'no participant id');
  const start = joined.avatarPosition;

  await page.keyboard.down('KeyW');
  await sleep(1500);
  await page.keyboard.up('KeyW');
  // The release sends {0, 0}: wait until the avatar stands.
  const end = await waitFor('the avatar to stop', async () => {
    const a = (await stateOf(page)).avatarPosition;
    await sleep(300);
    const b = (await stateOf(page)).avatarPosition;
    return Math.hypot(b.x - a.x, b.y - a.y) < 0.05 ? b : null;
  });
  const dx = end.x - start.x;
  const dy = end.y - start.y;
  console.log(`avatar ${joined.avatar} from (${start.x.toFixed(2)}, ${start.y.toFixed(2)}) to (${end.x.toFixed(2)}, ${end.y.toFixed(2)})`);
  assert.ok(dx > 0.5, `the avatar moved ${dx.toFixed(2)} m along x, expected > 0.5`);
  assert.ok(Math.abs(dy) < 0.25 * dx, `the avatar strayed ${dy.toFixed(2)} m along y for ${dx.toFixed(2)} m along x`);

  await s.stopServer();
  const inputs = s.query("SELECT summary FROM inputs WHERE topic = 'velos/avatar' ORDER BY seq");
  const velocities = inputs
    .map((r) => /at velocity (\S+) (\S+)/.exec(r.summary))
    .filter(Boolean)
    .map((m) => [Number(m[1]), Number(m[2])]);
  const forward = velocities.filter(([vx, vy]) => vx > 1.0 && Math.abs(vy) < 0.1 * vx);
  console.log(`${velocities.length} velocity inputs recorded, ${forward.length} towards +x`);
  // Held 1.5 s with a repeat every 250 ms: the first press and about five repeats.
  assert.ok(forward.length >= 3, `expected velocity inputs towards +x, got ${JSON.stringify(velocities)}`);
  assert.ok(velocities.some(([vx, vy]) => vx === 0 && vy === 0), 'no stop ({0, 0}) was recorded');
});
