// A crew member clicks the closed door D3 in the top view: the server opens it (the page's events
// and the recording both say door_opened D3), and the page draws it open.
import assert from 'node:assert/strict';
import { runWebTest, waitForPage } from './support/session.mjs';

await runWebTest('crew_door', async (s) => {
  const page = await s.open({ role: 'crew', camera: 'top' });
  const door = await page.evaluate(() => window.velos.scene.doors.find((d) => d.name === 'D3'));
  assert.ok(door, 'the scene has no door D3');
  assert.equal(door.open, false, 'D3 should be closed at the start');
  const at = await page.evaluate((d) => {
    const p = window.velos.project((d.min[0] + d.max[0]) / 2, (d.min[1] + d.max[1]) / 2, window.velos.scene.decks[0].z + 2.0);
    return { ...p, onCanvas: document.elementFromPoint(p.px, p.py)?.id === 'view' };
  }, door);
  assert.ok(at.onCanvas, `the door's pixel (${at.px}, ${at.py}) is covered by something other than the picture`);
  await page.mouse.click(at.px, at.py);

  await waitForPage(page, 'door_opened D3', () => window.velos.state.events.some((e) => e.kind === 'door_opened' && e.subject === 'D3'), 10000);
  await waitForPage(page, 'the page to show D3 open', () => window.velos.state.doorsOpen.D3 === true, 5000);

  await s.stopServer();
  const rows = s.query("SELECT kind, subject FROM events WHERE kind = 'door_opened'");
  assert.ok(rows.some((r) => r.subject === 'D3'), `the recording has no door_opened D3: ${JSON.stringify(rows)}`);
});
