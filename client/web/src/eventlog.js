// The session's events and the gateway's refusals as a scrolling log, newest at the bottom.

const MAX_LINES = 200;

function describe(e) {
  const parts = [e.kind];
  if (e.subject) parts.push(e.subject);
  if (e.agent >= 0) parts.push(`agent ${e.agent}`);
  if (e.detail) parts.push(e.detail);
  return parts.join(' ');
}

export class EventLog {
  constructor(element) {
    this.element = element;
  }

  add(text, kind) {
    const line = document.createElement('div');
    line.className = `log-line ${kind}`;
    line.textContent = text;
    this.element.appendChild(line);
    while (this.element.childElementCount > MAX_LINES) this.element.firstElementChild.remove();
    this.element.scrollTop = this.element.scrollHeight;
  }

  event(e) {
    const t = Number.isFinite(e.sim_time) ? e.sim_time.toFixed(1) : '?';
    this.add(`${t} s  ${describe(e)}`, 'event');
  }

  refused(r) {
    this.add(`refused ${r.request}: ${r.why}`, 'refused');
  }

  note(text) {
    this.add(text, 'note');
  }
}
