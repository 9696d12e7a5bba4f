// The top view as a picture: with the session paused (so that the picture and the positions
// agree), a body is drawn in its palette colour and plain floor in the floor's, both lit as the
// capture lights them. The PNG is read back from the file; the canvas is a second opinion only.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { runWebTest, stateOf, waitForPage } from './support/session.mjs';
import { readPng } from './support/png.mjs';
import { readGlbTriangles } from './support/glb.mjs';
import { waitFor } from './support/wait.mjs';

// The capture's light (render/gl/Renderer.cpp): colour * (0.45 + 0.55 n.L), L = (0.35, 0.25, 0.9)
// normalised; a face looking straight up has n.L = 0.9023, so k = 0.946.
const L_Z = 0.9 / Math.hypot(0.35, 0.25, 0.9);
const K_UP = 0.45 + 0.55 * L_Z;
// Tolerances, in 8-bit levels. Floor: a flat face straight up, so only rounding and the GPU's
// (SwiftShader's) precision differ from the figure: 8. Body: the top of a flat-shaded capsule,
// whose facets lean up to ~25 degrees from straight up, so k is 0.86..0.95 (about 10% of the
// colour, up to 23 levels) plus rounding: 30, with the hue checked on its own as well.
const FLOOR_TOLERANCE = 8;
const BODY_TOLERANCE = 30;

const lit = (rgb, k = K_UP) => rgb.map((c) => c * k * 255);
const near = (a, b, tol) => a.every((v, i) => Math.abs(v - b[i]) <= tol);

function incentre([a, b, c]) {
  const side = (p, q) => Math.hypot(p[0] - q[0], p[1] - q[1]);
  const la = side(b, c), lb = side(c, a), lc = side(a, b);
  const perimeter = la + lb + lc;
  const area = Math.abs((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])) / 2;
  return {
    x: (la * a[0] + lb * b[0] + lc * c[0]) / perimeter,
    y: (la * a[1] + lb * b[1] + lc * c[1]) / perimeter,
    r: perimeter > 0 ? (2 * area) / perimeter : 0,
  };
}

function inside([x, y], polygon) {
  let yes = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
    const [xi, yi] = polygon[i], [xj, yj] = polygon[j];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) yes = !yes;
  }
  return yes;
}

await runWebTest('screenshot_top', async (s) => {
  const page = await s.open({ role: 'designer', camera: 'top', width: 1000, height: 800 });
  await waitForPage(page, 'the decks to load', () => window.velos.state.decksLoaded, 20000);
  // Bodies in a group's colour rather than the grey of waiting, if they set off soon enough.
  await waitForPage(page, 'someone walking', () => window.velos.agents().some((a) => !(a.flags & 1) && (a.status === 1 || a.status === 2)), 20000)
    .catch(() => null);

  await waitForPage(page, 'the session to run', () => window.velos.state.session?.status === 'running', 10000);
  await page.click('#pause');
  await waitForPage(page, 'the session to pause', () => window.velos.state.session?.status === 'paused', 10000);
  await page.$eval('#panel', (panel) => (panel.open = false)); // the whole deck in the picture
  const settled = await waitFor('the newest frame to stay put', async () => {
    const a = await page.evaluate(() => ({ tick: window.velos.state.lastFrame.tick, rendered: window.velos.state.rendered }));
    await new Promise((r) => setTimeout(r, 400));
    const b = await page.evaluate(() => ({ tick: window.velos.state.lastFrame.tick, rendered: window.velos.state.rendered }));
    return a.tick === b.tick && b.rendered > a.rendered + 2 ? b : null;
  });

  const artifacts = s.artifacts;
  fs.mkdirSync(artifacts, { recursive: true });
  const file = path.join(artifacts, 'web-top.png');
  await page.screenshot({ path: file, type: 'png' });
  const png = readPng(fs.readFileSync(file));
  assert.equal(png.width, 1000);
  assert.equal(png.height, 800);

  const { scene, agents, groupOf } = await page.evaluate(() => ({
    scene: window.velos.scene,
    agents: window.velos.agents(),
    groupOf: window.velos.state.groups?.of_agent ?? [],
  }));
  assert.equal((await stateOf(page)).lastFrame.tick, settled.tick, 'a frame arrived while paused');
  const deckZ = scene.decks[0].z;
  const onCanvas = (x, y, z) =>
    page.evaluate(([x, y, z]) => {
      const p = window.velos.project(x, y, z);
      const hit = document.elementFromPoint(p.px, p.py);
      return { ...p, onCanvas: hit?.id === 'view' };
    }, [x, y, z]);
  const clearOfDoors = (c) =>
    (scene.doors ?? []).every((d) => c.x < d.min[0] - 1 || c.x > d.max[0] + 1 || c.y < d.min[1] - 1 || c.y > d.max[1] + 1);
  const clearOf = (x, y, r) => agents.every((o) => Math.hypot(o.x - x, o.y - y) >= r);

  // A body: walking (a group colour) if any walks, else waiting (grey); not an avatar; alone.
  const palette = scene.palette;
  const candidates = agents
    .filter((a) => !(a.flags & 1) && a.status <= 2)
    .sort((a, b) => (b.status === 0 ? 0 : 1) - (a.status === 0 ? 0 : 1));
  let body = null;
  for (const a of candidates) {
    if (!agents.every((o) => o === a || Math.hypot(o.x - a.x, o.y - a.y) >= 0.8)) continue;
    const p = await onCanvas(a.x, a.y, deckZ + scene.body.height);
    if (p.onCanvas) {
      body = { ...a, ...p };
      break;
    }
  }
  assert.ok(body, `no lone body in view among ${agents.length} agents`);
  const groups = palette.groups;
  const colour = body.status === 0 ? palette.waiting : groups[(groupOf[body.id] ?? 0) % groups.length];
  const expected = lit(colour);
  const seen = png.pixel(body.px, body.py);
  console.log(`body ${body.id} status ${body.status} at (${body.x.toFixed(2)}, ${body.y.toFixed(2)}) -> px (${body.px.toFixed(0)}, ${body.py.toFixed(0)}): ` +
    `${seen} expected ~${expected.map(Math.round)}`);
  assert.ok(near(seen, expected, BODY_TOLERANCE), `body pixel ${seen} is not near ${expected.map(Math.round)}`);
  if (body.status !== 0) {
    // The hue: the channel that leads in the palette colour leads in the picture, clearly.
    const lead = colour.indexOf(Math.max(...colour));
    for (let i = 0; i < 3; ++i)
      if (colour[lead] - colour[i] > 0.2) assert.ok(seen[lead] > seen[i] + 30, `hue: channel ${lead} of ${seen} should lead channel ${i}`);
  } else {
    assert.ok(Math.max(...seen) - Math.min(...seen) < 20, `grey body looks coloured: ${seen}`);
  }

  // Plain floor: the roomiest floor-coloured triangle of the deck's mesh with no one near it, and
  // outside the scene's areas (an assembly station's floor is drawn over it in its own colour) and
  // away from doors (drawn over the floor of their doorway).
  const glb = await page.evaluate(async (token) => {
    const r = await fetch(`/api/decks.glb?token=${token}`);
    return Array.from(new Uint8Array(await r.arrayBuffer()));
  }, s.tokens.designer);
  const floorColour = palette.floor;
  const floors = readGlbTriangles(Buffer.from(glb))
    .filter((t) => near(t.colour, floorColour, 0.002) && t.points.every((p) => Math.abs(p[2] - deckZ) < 0.05))
    .map((t) => incentre(t.points))
    .filter((c) => c.r > 0.4 && clearOf(c.x, c.y, 1.5) && !(scene.areas ?? []).some((a) => inside([c.x, c.y], a.polygon)) && clearOfDoors(c))
    .sort((a, b) => b.r - a.r);
  let floor = null;
  for (const c of floors) {
    const p = await onCanvas(c.x, c.y, deckZ);
    if (p.onCanvas) {
      floor = { ...c, ...p };
      break;
    }
  }
  assert.ok(floor, 'no plain floor in view');
  const floorSeen = png.pixel(floor.px, floor.py);
  const floorExpected = lit(floorColour);
  console.log(`floor at (${floor.x.toFixed(2)}, ${floor.y.toFixed(2)}) -> px (${floor.px.toFixed(0)}, ${floor.py.toFixed(0)}): ${floorSeen} expected ~${floorExpected.map(Math.round)}`);
  assert.ok(near(floorSeen, floorExpected, FLOOR_TOLERANCE), `floor pixel ${floorSeen} is not near ${floorExpected.map(Math.round)}`);

  // Second opinion: the canvas's own pixels where the PNG was read.
  const fromCanvas = await page.evaluate((points) => {
    const src = document.getElementById('view');
    const c = document.createElement('canvas');
    c.width = src.width;
    c.height = src.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(src, 0, 0);
    return points.map(([x, y]) => Array.from(ctx.getImageData(Math.round(x), Math.round(y), 1, 1).data.slice(0, 3)));
  }, [[body.px, body.py], [floor.px, floor.py]]);
  assert.ok(near(fromCanvas[0], seen, 4), `canvas ${fromCanvas[0]} and PNG ${seen} disagree at the body`);
  assert.ok(near(fromCanvas[1], floorSeen, 4), `canvas ${fromCanvas[1]} and PNG ${floorSeen} disagree on the floor`);
  console.log(`picture kept: ${file}`);
});
