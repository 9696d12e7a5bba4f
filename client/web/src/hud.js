// The head-up display: the session's figures as text, refreshed a few times a second.

function fixed(v, digits = 1) {
  return Number.isFinite(v) ? v.toFixed(digits) : '-';
}

export class Hud {
  constructor(element) {
    this.element = element;
  }

  update(state) {
    const s = state.session ?? {};
    const degrees = Number.isFinite(s.heading) ? (s.heading * 180) / Math.PI : NaN;
    const connection = state.closed
      ? `closed ${state.closed.code}${state.closed.reason ? ': ' + state.closed.reason : ''}`
      : state.connected ? 'connected' : 'connecting';
    const who = state.welcome ? `${state.welcome.name} (${state.welcome.role})` : '';
    const lines = [
      `${who}  ${connection}`,
      `t ${fixed(s.sim_time ?? state.ship?.sim_time)} s   ${s.status ?? '-'}   ${s.speed > 0 ? `x${fixed(s.speed, 2)}` : s.speed === 0 ? 'as fast as it steps' : ''}`,
      `sea Hs ${fixed(s.hs)} m  Tp ${fixed(s.tp)} s  heading ${fixed(degrees, 0)}\u00b0`,
      `arrived ${s.arrived ?? '-'} / ${s.agents ?? '-'}   MII ${state.miiCount}`,
      `${fixed(state.fps, 0)} frames/s drawn (${fixed(state.frameFps, 0)} agent frames/s)`,
    ];
    this.element.textContent = lines.join('\n');
  }
}
