// Clicks and drags on the picture. A drag turns the view (follow, first person; OrbitControls
// does its own in overview). A click picks what is under it: a door, a blocked area, or a point
// on the deck, converted from the world to the ship frame by undoing the ship group's transform.
import * as THREE from 'three';

const CLICK_SLOP = 5; // CSS px: moved less than this between press and release, it is a click

/// rig: CameraRig; pickables(): {doors, areas, deckMeshes}; onDoor(name), onBlocked(area) and
/// onDeck({x, y, z}) act on what was clicked, the first two returning whether they took it.
export function startPointer({ canvas, rig, ship, pickables, onDoor, onBlocked, onDeck }) {
  const raycaster = new THREE.Raycaster();
  let press = null;

  function ndc(e) {
    const r = canvas.getBoundingClientRect();
    return new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
  }

  function click(e) {
    raycaster.setFromCamera(ndc(e), rig.camera);
    const { doors, areas, deckMeshes } = pickables();
    const door = doors?.pick(raycaster);
    if (door && onDoor(door)) return;
    const blocked = areas?.pick(raycaster);
    if (blocked && onBlocked(blocked)) return;
    const hits = raycaster.intersectObjects(deckMeshes ?? [], false);
    if (!hits.length) return;
    const local = ship.worldToLocal(hits[0].point.clone());
    onDeck({ x: local.x, y: local.y, z: local.z });
  }

  canvas.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    press = { x: e.clientX, y: e.clientY, lastX: e.clientX, lastY: e.clientY, dragged: false };
  });
  canvas.addEventListener('pointermove', (e) => {
    if (document.pointerLockElement === canvas) {
      rig.turn(e.movementX, e.movementY);
      return;
    }
    if (!press) return;
    if (Math.hypot(e.clientX - press.x, e.clientY - press.y) >= CLICK_SLOP) press.dragged = true;
    if (press.dragged) rig.turn(e.clientX - press.lastX, e.clientY - press.lastY);
    press.lastX = e.clientX;
    press.lastY = e.clientY;
  });
  canvas.addEventListener('pointerup', (e) => {
    if (e.button !== 0 || !press) return;
    const wasClick = !press.dragged && Math.hypot(e.clientX - press.x, e.clientY - press.y) < CLICK_SLOP;
    press = null;
    if (!wasClick) return;
    if (rig.mode === 'first') {
      if (document.pointerLockElement !== canvas) canvas.requestPointerLock?.();
      return;
    }
    click(e);
  });
}
