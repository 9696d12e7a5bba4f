// A recording served by the gateway (welcome.replay): a timeline to seek, play and pause, and the
// speed it plays at. The gateway moves this browser along it; session.sim_time says where it is.
import { message } from './protocol.js';

const SPEEDS = [0.5, 1, 2, 4, 8];

function el(tag, props) {
  return Object.assign(document.createElement(tag), props);
}

export class ReplayBar {
  constructor(container, send, duration) {
    this.send = send;
    this.duration = Number.isFinite(duration) && duration > 0 ? duration : 0;
    this.dragging = false;
    this.range = el('input', { type: 'range', min: '0', step: '0.1', id: 'replay-time', value: '0' });
    this.range.max = String(this.duration || 1);
    this.range.oninput = () => (this.dragging = true);
    this.range.onchange = () => {
      this.dragging = false;
      this.send(message.replay('seek', { t: Number(this.range.value) }));
    };
    const play = el('button', { type: 'button', textContent: 'Play', id: 'replay-play' });
    play.onclick = () => this.send(message.replay('play', { speed: Number(this.speed.value) }));
    const pause = el('button', { type: 'button', textContent: 'Pause', id: 'replay-pause' });
    pause.onclick = () => this.send(message.replay('pause'));
    this.speed = el('select', { id: 'replay-speed' });
    for (const s of SPEEDS) this.speed.append(el('option', { value: String(s), textContent: `${s}x` }));
    this.speed.value = '1';
    this.speed.onchange = () => this.send(message.replay('play', { speed: Number(this.speed.value) }));
    this.label = el('span', { className: 'replay-time' });
    this.element = el('div', { id: 'replay', className: 'section' });
    const row = el('div', { className: 'row' });
    row.append(play, pause, this.speed);
    this.element.append(el('div', { className: 'title', textContent: 'replay' }), row, this.range, this.label);
    container.append(this.element);
  }

  /// Follows the timeline; with no duration given, its end grows with what has been seen.
  show(simTime) {
    if (!Number.isFinite(simTime)) return;
    if (simTime > this.duration) {
      this.duration = simTime;
      this.range.max = String(simTime);
    }
    if (!this.dragging) this.range.value = String(simTime);
    this.label.textContent = ` ${simTime.toFixed(1)} / ${this.duration.toFixed(1)} s`;
  }
}
