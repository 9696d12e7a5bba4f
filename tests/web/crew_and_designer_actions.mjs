// The rest of what crew and designers do from the page, each checked in the server's recording:
// the crew guides a group to a clicked point, blocks a rectangle by two clicks, sounds the alarm;
// the designer changes the sea state and heading, the speed, and resets with a new seed.
import assert from 'node:assert/strict';
import { runWebTest, waitForPage } from './support/session.mjs';

/// Clicks the top view where the ship-frame point (x, y) on the deck is drawn.
async function clickDeck(page, x, y) {
  const p = await page.evaluate(([x, y]) => {
    const q = window.velos.project(x, y, window.velos.scene.decks[0].z);
    return { ...q, onCanvas: document.elementFromPoint(q.px, q.py)?.id === 'view' };
  }, [x, y]);
  assert.ok(p.onCanvas, `(${x}, ${y}) is not on the picture`);
  await page.mouse.click(p.px, p.py);
}

const hasEvent = (page, kind) => waitForPage(page, kind, (k) => window.velos.state.events.some((e) => e.kind === k), 10000, kind);

await runWebTest('crew_and_designer_actions', async (s) => {
  const crew = await s.open({ role: 'crew', camera: 'top' });
  await crew.$eval('#panel', (panel) => (panel.open = true));
  await crew.select('#guide-group', 'group-B');
  await crew.click('#guide');
  await clickDeck(crew, 4.0, -6.0);  // in the lounge
  await hasEvent(crew, 'group_guided');
  await crew.click('#block');
  await clickDeck(crew, 5.0, -7.0);  // the lounge's starboard aft corner: clear of the panel and the log
  await clickDeck(crew, 8.0, -10.0);
  await hasEvent(crew, 'area_blocked');
  await crew.click('#alarm');
  await hasEvent(crew, 'alarm');

  const designer = await s.open({ role: 'designer', camera: 'overview' });
  await designer.$eval('#panel', (panel) => (panel.open = true));
  const setValue = (id, v) => designer.$eval(id, (el, v) => (el.value = v), String(v));
  await setValue('#hs', 3);
  await setValue('#tp', 9);
  await setValue('#heading', 45);
  await designer.click('#apply-sea');
  await waitForPage(designer, 'the new sea state', () => {
    const ss = window.velos.state.session;
    return ss && Math.abs(ss.hs - 3) < 1e-9 && Math.abs(ss.tp - 9) < 1e-9 && Math.abs(ss.heading - Math.PI / 4) < 1e-9;
  }, 15000);
  await designer.select('#speed', '2');
  await waitForPage(designer, 'speed 2', () => window.velos.state.session?.speed === 2, 10000);
  await setValue('#seed', 5);
  await designer.click('#reset');
  await waitForPage(designer, 'the reset with seed 5', () => window.velos.state.session?.seed === 5, 15000);

  await s.stopServer();
  const kinds = s.query('SELECT kind, subject, detail FROM events');
  const of = (k) => kinds.filter((e) => e.kind === k);
  assert.ok(of('group_guided').some((e) => e.subject === 'group-B'), `no group_guided group-B: ${JSON.stringify(kinds)}`);
  assert.equal(of('area_blocked').length, 1);
  assert.equal(of('alarm').length, 1);
  assert.ok(of('sea_state_changed').length >= 1);
  assert.equal(of('speed_changed').length, 1);
  assert.ok(of('reset').some((e) => e.detail.includes('seed 5')), `no reset to seed 5: ${JSON.stringify(of('reset'))}`);
  const guides = s.query("SELECT summary FROM inputs WHERE topic = 'velos/crew'");
  assert.equal(guides.length, 3, `the crew's inputs: ${JSON.stringify(guides)}`);
}, { serverArgs: ['--case', 'beam-sea'] });
