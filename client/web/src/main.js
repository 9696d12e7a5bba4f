// The page: fetch the scene, build the picture, connect, and draw the newest frame each time the
// browser paints. window.velos is the read-only view the browser tests use.
import * as THREE from 'three';
import { fetchScene, apiUrl } from './api.js';
import { connect, webSocketUrl } from './connection.js';
import { decodeFrame, indexOfAgent } from './protocol.js';
import { createState, agentsOf } from './state.js';
import { createSceneView } from './sceneview.js';
import { loadDeck } from './deck.js';
import { Doors } from './doors.js';
import { Areas } from './areas.js';
import { Bodies } from './bodies.js';
import { applyShipMotion } from './ship.js';
import { CameraRig, CAMERA_MODES } from './camera.js';
import { Hud } from './hud.js';
import { EventLog } from './eventlog.js';
import { Controls } from './controls.js';
import { startKeyWalking } from './input.js';
import { startPointer } from './pointer.js';
import { messageHandler } from './messages.js';
import { VrRig } from './vr.js';
import { ReplayBar } from './replay.js';
import { deckZByIndex } from './deckz.js';

const params = new URLSearchParams(location.search);
const token = params.get('token') ?? '';
const askedCamera = CAMERA_MODES.includes(params.get('camera')) ? params.get('camera') : null;

const state = createState();
let socket = null;
let drawnFrame = null;
let projectPoint = () => null;

window.velos = {
  state,
  project: (x, y, z) => projectPoint(x, y, z),
  send: (obj) => socket?.sendRaw(JSON.stringify(obj)),
  sendRaw: (data) => socket?.sendRaw(data),
  agents: () => agentsOf(drawnFrame),
};

const banner = document.getElementById('banner');
function showBanner(text) {
  banner.textContent = text;
  banner.hidden = !text;
}

async function start() {
  if (!token) return showBanner('No invitation: open this page as /?token=YOUR_TOKEN');
  let scene;
  try {
    scene = await fetchScene(token);
    state.httpStatus = 200;
    window.velos.scene = scene;
  } catch (e) {
    state.httpStatus = e.status ?? null;
    return showBanner(e.status === 401 ? 'This invitation is not valid (HTTP 401).' : String(e.message ?? e));
  }

  const canvas = document.getElementById('view');
  const view = createSceneView(canvas, scene);
  state.gpu = view.gpu;
  const rig = new CameraRig(scene, view.ship, canvas);
  rig.setMode(askedCamera ?? 'overview');
  const vr = new VrRig(view.renderer, view.world);
  vr.offer(document.getElementById('vr'));

  const log = new EventLog(document.getElementById('log'));
  const hud = new Hud(document.getElementById('hud'));
  const doors = new Doors(scene, view.ship);
  const areas = new Areas(scene, view.ship);
  const bodies = new Bodies(scene, view.ship);
  for (const d of scene.doors ?? []) state.doorsOpen[d.name] = !!d.open;
  let deckMeshes = [];
  loadDeck(apiUrl('decks.glb', token))
    .then(({ root, meshes }) => {
      view.ship.add(root);
      deckMeshes = meshes;
      state.decksLoaded = true;
    })
    .catch((e) => log.note(`the decks did not load: ${e.message ?? e}`));

  const send = (obj) => socket?.send(obj);
  const controls = new Controls({ panel: document.getElementById('controls'), send, rig, scene, log });
  let replay = null;
  const may = () => new Set(state.welcome?.may ?? []);

  const handle = messageHandler({
    state, log, bodies, doors, areas,
    onWelcome(m) {
      if (!askedCamera) rig.setMode(may().has('move') ? 'follow' : 'overview');
      controls.build(m);
      if (m.replay && !replay) replay = new ReplayBar(document.getElementById('controls'), send, m.duration);
    },
    onSession(m) {
      controls.showSession(m);
      replay?.show(m.sim_time);
    },
    onReset() {
      for (const d of scene.doors ?? []) {
        doors.setOpen(d.name, !!d.open);
        state.doorsOpen[d.name] = !!d.open;
      }
      for (const name of [...areas.blocked.keys()]) areas.unblock(name);
    },
  });

  let pendingFrame = null;
  socket = connect(webSocketUrl(token), {
    onOpen: () => (state.connected = true),
    onMessage: handle,
    onFrame(buffer) {
      const f = decodeFrame(buffer);
      if (!f) return log.note('a binary message that is not a frame');
      state.framesReceived += 1;
      state.lastReceived = { tick: f.tick, count: f.count };
      pendingFrame = f;
    },
    onClose(code, reason) {
      state.connected = false;
      state.closed = { code, reason };
      showBanner(`Disconnected: ${code}${reason ? ' ' + reason : ''}`);
      log.note(`connection closed ${code} ${reason}`);
    },
  });

  startKeyWalking({ facing: () => rig.facing(), send: (m) => may().has('move') && send(m) });
  startPointer({
    canvas, rig, ship: view.ship,
    pickables: () => ({ doors, areas, deckMeshes }),
    onDoor(name) {
      if (!may().has('crew')) return false;
      const open = doors.isOpen(name);
      send({ type: 'crew', action: open ? 'close_door' : 'open_door', name });
      return true;
    },
    onBlocked(area) {
      if (!may().has('crew')) return false;
      controls.unblock(area);
      return true;
    },
    onDeck(at) {
      if (controls.takeDeckClick(at)) return;
      if (may().has('go') && state.avatar >= 0) send({ type: 'go', x: at.x, y: at.y });
    },
  });
  window.addEventListener('keydown', (e) => {
    if (e.code === 'KeyC' && !e.target?.tagName?.match(/INPUT|SELECT/)) {
      rig.setMode(CAMERA_MODES[(CAMERA_MODES.indexOf(rig.mode) + 1) % CAMERA_MODES.length]);
      controls.showCamera(rig.mode);
    }
  });

  const size = { width: 1, height: 1 };
  function resize() {
    Object.assign(size, view.resize());
    rig.resize(size.width, size.height);
  }
  window.addEventListener('resize', resize);
  resize();

  projectPoint = (x, y, z) => {
    const p = new THREE.Vector3(x, y, z ?? scene.decks?.[0]?.z ?? 0).applyMatrix4(view.ship.matrixWorld).project(rig.camera);
    return { px: ((p.x + 1) / 2) * size.width, py: ((1 - p.y) / 2) * size.height };
  };

  let second = performance.now();
  let hudShown = second;
  let renders = 0;
  let framesThisSecond = 0;
  view.renderer.setAnimationLoop(() => {
    applyShipMotion(view.ship, state.ship);
    if (pendingFrame) {
      bodies.update(pendingFrame);
      drawnFrame = pendingFrame;
      pendingFrame = null;
      state.frames += 1;
      framesThisSecond += 1;
      state.lastFrame = { tick: drawnFrame.tick, count: drawnFrame.count };
      const i = indexOfAgent(drawnFrame, state.avatar ?? -1);
      state.avatarPosition = i >= 0 ? { x: drawnFrame.x[i], y: drawnFrame.y[i] } : null;
    }
    rig.update(state.avatarPosition);
    if (vr.presenting) {
      const feet = state.avatarPosition ?? { x: rig.orbit.target.x, y: rig.orbit.target.y };
      const i = indexOfAgent(drawnFrame, state.avatar ?? -1);
      vr.place(view.ship, { ...feet, z: deckZByIndex(scene, i >= 0 ? drawnFrame.deck[i] : 0) }, rig.facing());
      view.renderer.render(view.world, vr.camera);
    } else {
      view.renderer.render(view.world, rig.camera);
    }
    state.rendered += 1;
    renders += 1;
    const now = performance.now();
    if (now - second >= 1000) {
      state.fps = (renders * 1000) / (now - second);
      state.frameFps = (framesThisSecond * 1000) / (now - second);
      renders = 0;
      framesThisSecond = 0;
      second = now;
    }
    if (now - hudShown >= 250) {
      hud.update(state);
      hudShown = now;
    }
  });
  hud.update(state);
}

start();
