// The buttons a role has, built from welcome.may: crew actions for crew and designers, the
// session's controls and the hazard zones' states for designers, the camera for everyone. Doors are toggled by clicking them,
// blocked areas lifted by clicking them; guiding a group and blocking an area take deck clicks.
import { message } from './protocol.js';
import { CAMERA_MODES } from './camera.js';
import { deckIdAt } from './deckz.js';

const SPEEDS = [0.5, 1, 2, 4];

function el(tag, props = {}, children = []) {
  const e = Object.assign(document.createElement(tag), props);
  for (const c of children) e.append(c);
  return e;
}

function button(label, onClick, id) {
  return el('button', { type: 'button', textContent: label, id: id ?? '', onclick: onClick });
}

function numberInput(id, label, value, step) {
  const input = el('input', { type: 'number', id, value: String(value), step: String(step) });
  return { input, row: el('label', { className: 'field' }, [label + ' ', input]) };
}

export class Controls {
  /// panel: the element to fill; send(obj); rig: CameraRig; scene: /api/scene.
  constructor({ panel, send, rig, scene, log }) {
    this.panel = panel;
    this.send = send;
    this.rig = rig;
    this.scene = scene;
    this.log = log;
    this.pendingGuide = null; // group name waiting for a target click
    this.pendingBlock = null; // corners clicked so far of an area to block
    this.cameraSelect = null;
  }

  build(welcome) {
    this.panel.replaceChildren();
    const may = new Set(welcome?.may ?? []);
    this.panel.append(this.cameraSection());
    if (may.has('crew')) this.panel.append(this.crewSection());
    if (may.has('control')) this.panel.append(this.designerSection());
    if (may.has('hazard') && (this.scene.hazard_zones ?? []).length) this.panel.append(this.hazardSection());
  }

  /// A hazard zone's state (docs/hazards.md): the server checks the values as a time table's row
  /// and says why it refuses one. Empty fields: a factor of 1, clear air, a dry deck.
  hazardSection() {
    const zone = el('select', { id: 'hazard-zone' });
    for (const z of this.scene.hazard_zones) zone.append(el('option', { value: z.name, textContent: z.name }));
    const state = el('select', { id: 'hazard-state' });
    for (const s of ['passable', 'slowed', 'impassable']) state.append(el('option', { value: s, textContent: s }));
    const factor = numberInput('hazard-factor', 'speed \u00d7', '', 0.1);
    const visibility = numberInput('hazard-visibility', 'visibility m', '', 0.5);
    const water = numberInput('hazard-water', 'water m', '', 0.05);
    const send = () => {
      const fields = {};
      const value = (input) => (input.value === '' ? null : Number(input.value));
      if (value(factor.input) !== null) fields.speed_factor = value(factor.input);
      if (value(visibility.input) !== null) fields.visibility_m = value(visibility.input);
      if (value(water.input) !== null) fields.water_depth_m = value(water.input);
      this.send(message.hazard(zone.value, state.value, fields));
    };
    return el('div', { className: 'section' }, [
      el('div', { className: 'title', textContent: 'hazard' }),
      el('div', { className: 'row' }, [zone, state, button('Set', send, 'send-hazard')]),
      el('div', { className: 'row' }, [factor.row, visibility.row, water.row]),
    ]);
  }

  cameraSection() {
    const select = el('select', { id: 'camera-mode' });
    for (const m of CAMERA_MODES) select.append(el('option', { value: m, textContent: m }));
    select.value = this.rig.mode;
    select.onchange = () => {
      this.rig.setMode(select.value);
      select.blur();
    };
    this.cameraSelect = select;
    return el('div', { className: 'section' }, [el('label', { className: 'field' }, ['camera ', select])]);
  }

  showCamera(mode) {
    if (this.cameraSelect) this.cameraSelect.value = mode;
  }

  crewSection() {
    const groups = el('select', { id: 'guide-group' });
    for (const g of this.scene.groups ?? []) groups.append(el('option', { value: g, textContent: g }));
    const guide = button('Guide to\u2026', () => {
      this.pendingBlock = null;
      this.pendingGuide = groups.value || null;
      if (this.pendingGuide) this.log.note(`click the deck where ${this.pendingGuide} should go`);
    }, 'guide');
    const block = button('Block area\u2026', () => {
      this.pendingGuide = null;
      this.pendingBlock = [];
      this.log.note('click two opposite corners of the area to block (click a barrier to lift it)');
    }, 'block');
    const alarm = button('Alarm', () => this.send(message.crew('sound_alarm')), 'alarm');
    return el('div', { className: 'section' }, [el('div', { className: 'title', textContent: 'crew' }),
      el('div', { className: 'row' }, [groups, guide]),
      el('div', { className: 'row' }, [block, alarm]),
    ]);
  }

  designerSection() {
    const c = (kind, fields) => this.send(message.control(kind, fields));
    const speed = el('select', { id: 'speed' });
    for (const s of SPEEDS) speed.append(el('option', { value: String(s), textContent: `${s}x` }));
    speed.value = '1';
    speed.onchange = () => c('speed', { factor: Number(speed.value) });
    const seed = numberInput('seed', 'seed', 2, 1);
    const hs = numberInput('hs', 'Hs m', 0, 0.5);
    const tp = numberInput('tp', 'Tp s', 10, 0.5);
    const heading = numberInput('heading', 'heading \u00b0', 90, 5);
    const apply = () => {
      c('sea_state', { hs: Number(hs.input.value), tp: Number(tp.input.value) });
      c('heading', { heading: (Number(heading.input.value) * Math.PI) / 180 });
    };
    this.seaInputs = { hs: hs.input, tp: tp.input, heading: heading.input, seed: seed.input };
    return el('div', { className: 'section' }, [
      el('div', { className: 'title', textContent: 'session' }),
      el('div', { className: 'row' }, [
        (this.pauseButton = button('Pause', () => c('pause'), 'pause')),
        // A session waiting for its start (velos-server --wait-start) is started, not resumed.
        (this.resumeButton = button('Resume', () => c(this.status === 'waiting' ? 'start' : 'resume'), 'resume')),
        (this.stepButton = button('Step', () => c('step', { count: 1 }), 'step')),
        speed,
      ]),
      el('div', { className: 'row' }, [seed.row, button('Reset', () => c('reset', { count: Number(seed.input.value) }), 'reset')]),
      el('div', { className: 'row' }, [hs.row, tp.row]),
      el('div', { className: 'row' }, [heading.row, button('Apply', apply, 'apply-sea')]),
    ]);
  }

  /// Follows the session: which buttons make sense now, and its sea state in the inputs the first
  /// time it is known.
  showSession(session) {
    if (!this.seaInputs || !session) return;
    this.status = session.status;
    this.pauseButton.disabled = session.status !== 'running';
    this.resumeButton.disabled = session.status !== 'paused' && session.status !== 'waiting';
    this.resumeButton.textContent = session.status === 'waiting' ? 'Start' : 'Resume';
    this.stepButton.disabled = session.status !== 'paused';
    if (this.seaShown) return;
    this.seaShown = true;
    if (Number.isFinite(session.hs)) this.seaInputs.hs.value = String(session.hs);
    if (Number.isFinite(session.tp) && session.tp > 0) this.seaInputs.tp.value = String(session.tp);
    if (Number.isFinite(session.heading)) this.seaInputs.heading.value = String(Math.round((session.heading * 180) / Math.PI));
    if (Number.isFinite(session.seed)) this.seaInputs.seed.value = String(session.seed + 1);
  }

  /// A deck click while a guide or a block is pending goes to it; returns whether it was taken.
  takeDeckClick(at) {
    const deck = deckIdAt(this.scene, at.z);
    if (this.pendingGuide) {
      this.send(message.crew('guide_group', { name: this.pendingGuide, x0: at.x, y0: at.y, x1: at.x, y1: at.y, deck }));
      this.pendingGuide = null;
      return true;
    }
    if (this.pendingBlock) {
      this.pendingBlock.push(at);
      if (this.pendingBlock.length < 2) return true;
      const [a, b] = this.pendingBlock;
      this.send(message.crew('block_area', { x0: a.x, y0: a.y, x1: b.x, y1: b.y, deck }));
      this.pendingBlock = null;
      return true;
    }
    return false;
  }

  /// Lifts a blocked area by its corners (how the server knows it).
  unblock(area) {
    this.send(message.crew('unblock_area', { x0: area.min[0], y0: area.min[1], x1: area.max[0], y1: area.max[1], deck: area.deck }));
  }
}
