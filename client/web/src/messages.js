// What each of the gateway's JSON messages does to the page's state and pictures.

const MAX_KEPT = 5000; // events and refusals kept for the tests and the log

function keep(list, item) {
  list.push(item);
  if (list.length > MAX_KEPT) list.splice(0, list.length - MAX_KEPT);
}

/// parts: {state, log, bodies, doors, areas, onWelcome(msg), onSession(msg)} -> handle(msg)
export function messageHandler(parts) {
  const { state, log } = parts;

  function onEvent(e) {
    keep(state.events, e);
    log.event(e);
    switch (e.kind) {
      case 'door_opened':
      case 'door_closed':
        state.doorsOpen[e.subject] = e.kind === 'door_opened';
        parts.doors?.setOpen(e.subject, e.kind === 'door_opened');
        break;
      case 'area_blocked': parts.areas?.block(e.subject, e.detail); break;
      // A hazard zone is drawn as a door: closed while it is impassable (docs/hazards.md).
      case 'hazard_changed':
        state.doorsOpen[e.subject] = !String(e.detail ?? '').startsWith('impassable');
        parts.doors?.setOpen(e.subject, state.doorsOpen[e.subject]);
        break;
      case 'area_unblocked': parts.areas?.unblock(e.subject); break;
      case 'mii_started': state.miiCount += 1; break;
      case 'reset': parts.onReset?.(); break;
      default: break;
    }
  }

  const handlers = {
    welcome(m) {
      state.welcome = m;
      parts.onWelcome?.(m);
    },
    joined(m) {
      state.participant = m.participant;
      state.avatar = m.avatar;
      log.note(`joined as participant ${m.participant}${m.avatar >= 0 ? `, avatar ${m.avatar}` : ''}`);
    },
    join_failed(m) {
      state.joinFailed = m.why ?? '';
      log.note(`join failed: ${m.why}`);
    },
    session(m) {
      state.session = m;
      // A reset gives avatars new agents: follow mine by my participant id.
      const me = m.participants?.find((p) => p.id === state.participant);
      if (me && Number.isInteger(me.avatar)) state.avatar = me.avatar;
      parts.bodies?.setParticipants(m.participants);
      parts.onSession?.(m);
    },
    ship(m) {
      state.ship = m;
    },
    groups(m) {
      state.groups = m;
      parts.bodies?.setGroups(m.of_agent);
    },
    event: onEvent,
    refused(m) {
      keep(state.refused, m);
      log.refused(m);
    },
    pong(m) {
      keep(state.pongs, m);
    },
    // A replay went back on its timeline: what the events built is undone, and they come again.
    replay_seek(m) {
      state.events.length = 0;
      state.miiCount = 0;
      state.replaySeeks += 1;
      log.note(`replay from ${Number(m.t).toFixed(1)} s`);
      parts.onReset?.();
    },
  };

  return (msg) => {
    const h = msg && typeof msg === 'object' ? handlers[msg.type] : null;
    if (h) h(msg);
  };
}
