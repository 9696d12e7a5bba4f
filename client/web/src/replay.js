// A recording served by the gateway (welcome.replay): a timeline to seek, play and pause.
import { message } from './protocol.js';

export class ReplayBar {
  constructor(container, send, duration) {
    this.send = send;
    this.duration = Number.isFinite(duration) && duration > 0 ? duration : 0;
    this.dragging = false;
    this.range = Object.assign(document.createElement('input'), { type: 'range', min: '0', step: '0.1', id: 'replay-time' });
    this.range.max = String(this.duration || 1);
    this.range.oninput = () => (this.dragging = true);
    this.range.onchange = () => {
      this.dragging = false;
      this.send(message.replay('seek', Number(this.range.value)));
    };
    const play = Object.assign(document.createElement('button'), { type: 'button', textContent: 'Play', id: 'replay-play' });
    play.onclick = () => this.send(message.replay('play', Number(this.range.value)));
    const pause = Object.assign(document.createElement('button'), { type: 'button', textContent: 'Pause', id: 'replay-pause' });
    pause.onclick = () => this.send(message.replay('pause', Number(this.range.value)));
    this.label = Object.assign(document.createElement('span'), { className: 'replay-time' });
    this.element = Object.assign(document.createElement('div'), { id: 'replay', className: 'section' });
    this.element.append(play, pause, this.range, this.label);
    container.append(this.element);
  }

  /// Follows the session's clock; the end grows with what has been seen when no duration was given.
  show(simTime) {
    if (!Number.isFinite(simTime)) return;
    if (simTime > this.duration) {
      this.duration = simTime;
      this.range.max = String(simTime);
    }
    if (!this.dragging) this.range.value = String(simTime);
    this.label.textContent = `${simTime.toFixed(1)} / ${this.duration.toFixed(1)} s`;
  }
}
