// Walking with the keys: WASD or the arrows, shift to hurry. A `move` goes out on every change of
// the keys held and every 250 ms while any is held (the server forgets a velocity it stops
// hearing about), and one `move` {0, 0} when the last is released.
import { message } from './protocol.js';

const WALK = 1.2; // m/s
const HURRY = 2.0; // m/s
const REPEAT_MS = 250;

// Direction in the walker's own frame: forward +x, left +y (port, when facing forward).
const KEYS = {
  KeyW: [1, 0], ArrowUp: [1, 0],
  KeyS: [-1, 0], ArrowDown: [-1, 0],
  KeyA: [0, 1], ArrowLeft: [0, 1],
  KeyD: [0, -1], ArrowRight: [0, -1],
};

function typingInto(target) {
  const tag = target?.tagName;
  return tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA' || target?.isContentEditable;
}

/// facing(): the yaw W walks along, ship frame; send(obj) sends a message.
export function startKeyWalking({ facing, send }) {
  const held = new Set();
  let hurry = false;
  let timer = null;

  function velocity() {
    let f = 0;
    let l = 0;
    for (const code of held) {
      f += KEYS[code][0];
      l += KEYS[code][1];
    }
    const n = Math.hypot(f, l);
    if (n === 0) return [0, 0];
    const speed = hurry ? HURRY : WALK;
    const yaw = facing();
    const c = Math.cos(yaw);
    const s = Math.sin(yaw);
    // forward is (c, s), left is (-s, c)
    return [((f * c - l * s) / n) * speed, ((f * s + l * c) / n) * speed];
  }

  function sendNow() {
    const [vx, vy] = velocity();
    send(message.move(vx, vy));
  }

  function changed() {
    sendNow();
    if (held.size && !timer) timer = setInterval(sendNow, REPEAT_MS);
    if (!held.size && timer) {
      clearInterval(timer);
      timer = null;
    }
  }

  window.addEventListener('keydown', (e) => {
    if (typingInto(e.target)) return;
    if (e.code === 'ShiftLeft' || e.code === 'ShiftRight') {
      if (!hurry) {
        hurry = true;
        if (held.size) changed();
      }
      return;
    }
    if (!(e.code in KEYS)) return;
    e.preventDefault();
    if (held.has(e.code)) return; // auto-repeat: the timer already repeats
    held.add(e.code);
    changed();
  });
  window.addEventListener('keyup', (e) => {
    if (e.code === 'ShiftLeft' || e.code === 'ShiftRight') {
      hurry = false;
      if (held.size) changed();
      return;
    }
    if (!held.delete(e.code)) return;
    changed();
  });
  window.addEventListener('blur', () => {
    if (!held.size) return;
    held.clear();
    changed();
  });
}
