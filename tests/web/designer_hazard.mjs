// A designer sets a hazard from the page (docs/hazards.md, "Live"): on the hazard example, in a
// session waiting for its start, the designer closes the forward corridor; when the session
// starts, everyone is rerouted. A passenger has no hazard controls and its hazard message is
// refused; a zone the scene does not have is refused by the server, with the reason.
import assert from 'node:assert/strict';
import path from 'node:path';
import { runWebTest, stateOf, waitForPage } from './support/session.mjs';

const hasEvent = (page, kind, what = kind) =>
  waitForPage(page, what, (k) => window.velos.state.events.some((e) => e.kind === k), 15000, kind);

await runWebTest('designer_hazard', async (s) => {
  const passenger = await s.open({ role: 'passenger', camera: 'top', waitForFrames: false, waitForJoin: true });
  const welcome = (await stateOf(passenger)).welcome;
  assert.ok(!welcome.may.includes('hazard'), `a passenger may send ${welcome.may}`);
  assert.equal(await passenger.$('#send-hazard'), null, 'a passenger has hazard controls');
  await passenger.evaluate(() => window.velos.send({ type: 'hazard', zone: 'fwd-corridor', state: 'impassable' }));
  const refused = await waitForPage(passenger, 'a refusal', () => window.velos.state.refused[0], 5000);
  assert.equal(refused.request, 'hazard');

  const designer = await s.open({ role: 'designer', camera: 'top', waitForFrames: false, waitForJoin: true });
  assert.ok((await stateOf(designer)).welcome.may.includes('hazard'));
  await designer.$eval('#panel', (panel) => (panel.open = true));
  const zones = await designer.$$eval('#hazard-zone option', (os) => os.map((o) => o.value));
  assert.deepEqual(zones, ['fwd-corridor']);
  await designer.select('#hazard-state', 'impassable');
  await designer.click('#send-hazard');
  await hasEvent(designer, 'hazard_changed');
  const changed = (await stateOf(designer)).events.find((e) => e.kind === 'hazard_changed');
  assert.equal(changed.subject, 'fwd-corridor');
  assert.ok(changed.detail.startsWith('impassable'), changed.detail);

  await designer.evaluate(() => window.velos.send({ type: 'hazard', zone: 'galley', state: 'impassable' }));
  await waitForPage(designer, "the server's refusal",
    () => window.velos.state.events.some((e) => e.kind === 'rejected' && /no hazard zone 'galley'/.test(e.detail)), 15000);

  await designer.click('#resume');  // Start: the hazard takes effect at the first tick
  await waitForPage(designer, 'everyone rerouted', () => window.velos.state.events.filter((e) => e.kind === 'rerouted').length >= 40, 20000);

  await s.stopServer();
  const of = (k) => s.query(`SELECT subject, detail FROM events WHERE kind = '${k}'`);
  assert.equal(of('hazard_changed').length, 1);
  assert.equal(of('rerouted').length, 40, 'all 40 passengers sent to the aft exit');
  assert.equal(of('cut_off').length, 0);
  const inputs = s.query("SELECT summary FROM inputs WHERE topic = 'velos/hazard'");
  assert.equal(inputs.length, 2, `the designer's two hazard inputs, and not the passenger's: ${JSON.stringify(inputs)}`);
}, { scene: path.join(process.env.VELOS_SOURCE, 'scenes/hazard-fire'), serverArgs: ['--wait-start'] });
