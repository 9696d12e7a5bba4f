// Areas on the deck: assembly stations outlined (their floor colour is in the deck's mesh), and
// areas the crew blocks drawn as low barriers while they are blocked.
import * as THREE from 'three';
import { linearColour } from './colours.js';
import { deckZById } from './deckz.js';

const BARRIER_HEIGHT = 0.9; // m, as the capture
const OUTLINE_LIFT = 0.03; // m above the floor, so the outline is not lost in it

/// "X0 Y0 to X1 Y1 on deck D" (the server's area_blocked detail) -> {min, max, deck}, or null.
export function blockedAreaOf(detail) {
  const m = /^\s*(-?[\d.eE+-]+)\s+(-?[\d.eE+-]+)\s+to\s+(-?[\d.eE+-]+)\s+(-?[\d.eE+-]+)\s+on deck\s+(\d+)/.exec(detail ?? '');
  if (!m) return null;
  const [x0, y0, x1, y1, deck] = m.slice(1).map(Number);
  return { min: [Math.min(x0, x1), Math.min(y0, y1)], max: [Math.max(x0, x1), Math.max(y0, y1)], deck };
}

export class Areas {
  constructor(scene, parent) {
    this.scene = scene;
    this.parent = parent;
    this.blocked = new Map();
    this.barrierGeometry = new THREE.BoxGeometry(1, 1, 1).translate(0.5, 0.5, 0.5);
    this.barrierMaterial = new THREE.MeshLambertMaterial({ color: linearColour(scene.palette?.blocked, [0.85, 0.3, 0.05]) });
    const outline = new THREE.LineBasicMaterial({ color: linearColour([0.55, 0.45, 0.1]) });
    for (const a of scene.areas ?? []) {
      if (a.kind !== 'assembly' || !Array.isArray(a.polygon)) continue;
      const z = deckZById(scene, a.deck) + OUTLINE_LIFT;
      const points = a.polygon.map(([x, y]) => new THREE.Vector3(x, y, z));
      const line = new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(points), outline);
      line.name = `area ${a.name}`;
      parent.add(line);
    }
  }

  block(name, detail) {
    const area = blockedAreaOf(detail);
    if (!area) return;
    this.unblock(name);
    const mesh = new THREE.Mesh(this.barrierGeometry, this.barrierMaterial);
    mesh.position.set(area.min[0], area.min[1], deckZById(this.scene, area.deck));
    mesh.scale.set(area.max[0] - area.min[0], area.max[1] - area.min[1], BARRIER_HEIGHT);
    mesh.name = `blocked ${name}`;
    mesh.userData.area = { name, ...area };
    this.parent.add(mesh);
    this.blocked.set(name, mesh);
  }

  /// The blocked area hit by `raycaster` ({name, min, max, deck}), or null.
  pick(raycaster) {
    const hits = raycaster.intersectObjects([...this.blocked.values()], false);
    return hits.length ? hits[0].object.userData.area : null;
  }

  unblock(name) {
    const mesh = this.blocked.get(name);
    if (!mesh) return;
    this.parent.remove(mesh);
    this.blocked.delete(name);
  }
}
