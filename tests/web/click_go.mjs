// A passenger clicks the deck in the top view while the ship rolls (the beam-sea case): the avatar
// walks to the clicked point, so the click's ray met the heeled deck and came back to the ship
// frame where window.velos.project had put it.
import assert from 'node:assert/strict';
import { runWebTest, stateOf, waitForPage } from './support/session.mjs';

await runWebTest('click_go', async (s) => {
  const page = await s.open({ role: 'passenger', camera: 'top' });
  await waitForPage(page, 'the avatar and the decks', () => window.velos.state.avatarPosition && window.velos.state.decksLoaded, 15000);
  await waitForPage(page, 'the ship to heel', () => Math.abs(window.velos.state.ship?.rotation?.[0] ?? 0) > 0.01, 15000);
  const from = (await stateOf(page)).avatarPosition;
  const target = { x: from.x - 2.5, y: from.y - 3.0 }; // in the lounge, towards its middle
  const at = await page.evaluate((t) => {
    const p = window.velos.project(t.x, t.y, window.velos.scene.decks[0].z);
    return { ...p, onCanvas: document.elementFromPoint(p.px, p.py)?.id === 'view', roll: window.velos.state.ship.rotation[0] };
  }, target);
  assert.ok(at.onCanvas, `the target's pixel (${at.px}, ${at.py}) is covered`);

  // project() includes the heel: seen from straight above, a 10 m mast leans by 10 sin(roll).
  const lean = await page.evaluate((t) => {
    const z = window.velos.scene.decks[0].z;
    const foot = window.velos.project(t.x, t.y, z);
    const top = window.velos.project(t.x, t.y, z + 10);
    const metre = window.velos.project(t.x + 1, t.y, z).px - foot.px;
    return { pixels: Math.hypot(top.px - foot.px, top.py - foot.py), metre, roll: window.velos.state.ship.rotation[0] };
  }, target);
  const expectedLean = 10 * Math.abs(Math.sin(lean.roll)) * lean.metre;
  assert.ok(Math.abs(lean.pixels - expectedLean) < 0.3 * expectedLean + 1,
    `a 10 m mast leans ${lean.pixels.toFixed(1)} px at roll ${lean.roll.toFixed(3)}, expected ${expectedLean.toFixed(1)} px`);
  await page.mouse.click(at.px, at.py);
  const reached = await waitForPage(
    page,
    'the avatar to reach the clicked point',
    (t) => {
      const p = window.velos.state.avatarPosition;
      return p && Math.hypot(p.x - t.x, p.y - t.y) < 0.5 ? p : null;
    },
    15000,
    target,
  );
  console.log(`clicked (${target.x.toFixed(2)}, ${target.y.toFixed(2)}) at roll ${at.roll.toFixed(3)} rad; the avatar went from ` +
    `(${from.x.toFixed(2)}, ${from.y.toFixed(2)}) to (${reached.x.toFixed(2)}, ${reached.y.toFixed(2)})`);

  await s.stopServer();
  const goes = s.query("SELECT summary FROM inputs WHERE topic = 'velos/avatar' AND summary LIKE '% to %'");
  assert.equal(goes.length, 1, `expected one target input: ${JSON.stringify(goes)}`);
  const [x, y] = / to (\S+) (\S+)/.exec(goes[0].summary).slice(1).map(Number);
  assert.ok(Math.hypot(x - target.x, y - target.y) < 0.1, `the server was sent (${x}, ${y}) for a click at (${target.x}, ${target.y})`);
}, { serverArgs: ['--case', 'beam-sea'] });
