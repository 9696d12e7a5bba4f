// A crowd of more than 200 is drawn as discs, one point each (client/web/src/crowdpoints.js): in
// the top view's PNG, a lone walker's disc has its group's palette colour unlit, and the avatar is
// still a lit capsule. 300 people on an open deck, paused so that the picture and positions agree.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { runWebTest, waitForPage } from './support/session.mjs';
import { readPng } from './support/png.mjs';
import { waitFor } from './support/wait.mjs';

// Flat colour, no lighting: only rounding and SwiftShader's precision differ from the palette.
const DISC_TOLERANCE = 8;
const PEOPLE = 300;

function openDeckScene() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'velos-web-crowd-'));
  const width = Math.sqrt(PEOPLE / 2), length = 4 * width;
  fs.writeFileSync(path.join(dir, 'deck.obj'), `v 0 0 0\nv ${length} 0 0\nv ${length} ${width} 0\nv 0 ${width} 0\nf 1 2 3\nf 1 3 4\n`);
  fs.writeFileSync(path.join(dir, 'scene.yaml'), `velos_scene: 1
name: crowd-discs
simulation: {dt: 0.05, duration: 600, seed: 1}
geometry: {units: m, up: z, navmesh: {cell_size: 0.3}, decks: [{id: 1, name: Open deck, mesh: deck.obj, z: 0}]}
topology:
  points: {spawn: {deck: 1, at: [${length - 2}, ${width / 2}]}}
  areas:
    - {name: aft, kind: room, deck: 1, polygon: [[1, 1], [${length / 2}, 1], [${length / 2}, ${width - 1}], [1, ${width - 1}]]}
    - {name: fore, kind: assembly, deck: 1, polygon: [[${length - 3}, 1], [${length - 1}, 1], [${length - 1}, ${width - 1}], [${length - 3}, ${width - 1}]]}
minds:
  default:
    behaviours:
      - {kind: path_following, weight: 1.0, distance: 1.5, radius: 1.5}
      - {kind: separation, weight: 0.5, radius: 0.6}
populations:
  - {name: crowd, count: ${PEOPLE}, start: aft, target: fore, speed: {min: 0.4, max: 0.6}}
ship_motion: {source: none}
`);
  return path.join(dir, 'scene.yaml');
}

await runWebTest('crowd_discs', async (s) => {
  const page = await s.open({ role: 'designer', camera: 'top', width: 1000, height: 800 });
  await waitForPage(page, 'the decks to load', () => window.velos.state.decksLoaded, 20000);
  await waitForPage(page, 'people walking', () => window.velos.agents().filter((a) => a.status === 2).length > 50, 30000);
  await page.click('#pause');
  await waitForPage(page, 'the session to pause', () => window.velos.state.session?.status === 'paused', 10000);
  await page.$eval('#panel', (panel) => (panel.open = false));
  await waitFor('the newest frame to stay put', async () => {
    const a = await page.evaluate(() => ({ tick: window.velos.state.lastFrame.tick, rendered: window.velos.state.rendered }));
    await new Promise((r) => setTimeout(r, 400));
    const b = await page.evaluate(() => ({ tick: window.velos.state.lastFrame.tick, rendered: window.velos.state.rendered }));
    return a.tick === b.tick && b.rendered > a.rendered + 2 ? b : null;
  });
  fs.mkdirSync(s.artifacts, { recursive: true });
  const file = path.join(s.artifacts, 'web-crowd-discs.png');
  await page.screenshot({ path: file, type: 'png' });
  const png = readPng(fs.readFileSync(file));

  const { scene, agents } = await page.evaluate(() => ({ scene: window.velos.scene, agents: window.velos.agents() }));
  assert.ok(agents.length > 200, `${agents.length} agents: not a crowd`);
  const deckZ = scene.decks[0].z;
  const walkers = agents.filter((a) => !(a.flags & 1) && a.status === 2 && agents.every((o) => o === a || Math.hypot(o.x - a.x, o.y - a.y) >= 0.7));
  assert.ok(walkers.length > 0, 'no lone walker');
  const expected = scene.palette.groups[0].map((c) => c * 255);  // one population: group 0
  let checked = 0;
  for (const a of walkers.slice(0, 5)) {
    const p = await page.evaluate(([x, y, z]) => window.velos.project(x, y, z), [a.x, a.y, deckZ + 0.6 * scene.body.height]);
    const seen = png.pixel(p.px, p.py);
    console.log(`disc of ${a.id} at (${a.x.toFixed(2)}, ${a.y.toFixed(2)}) -> px (${p.px.toFixed(0)}, ${p.py.toFixed(0)}): ${seen}, expected ${expected.map(Math.round)}`);
    assert.ok(seen.every((v, i) => Math.abs(v - expected[i]) <= DISC_TOLERANCE), `disc pixel ${seen} is not the palette's ${expected.map(Math.round)}`);
    ++checked;
  }
  assert.ok(checked >= 1);

  // The designer's own avatar is not a disc: a gold capsule, lit (its top 0.86..0.95 of the palette's gold).
  const me = await page.evaluate(() => window.velos.state.avatar);
  const avatar = agents.find((a) => a.id === me);
  assert.ok(avatar && avatar.flags & 1, `the avatar ${me} is not in the frame`);
  const p = await page.evaluate(([x, y, z]) => window.velos.project(x, y, z), [avatar.x, avatar.y, deckZ + scene.body.height]);
  const seen = png.pixel(p.px, p.py);
  const gold = scene.palette.avatar.map((c) => c * 255);
  assert.ok(seen.every((v, i) => v >= 0.8 * gold[i] - 8 && v <= gold[i] + 8), `avatar pixel ${seen} is not the lit gold ${gold.map(Math.round)}`);
}, { scene: openDeckScene() });
