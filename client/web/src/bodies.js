// People: one InstancedMesh of a capsule, placed and coloured from each agent frame exactly as the
// capture colours them (docs/capture.md), and a name above each avatar. In a crowd of more than
// DETAILED_LIMIT, everyone but the avatars is a disc instead (crowdpoints.js).
import * as THREE from 'three';
import { Flag, Status } from './protocol.js';
import { linearColour } from './colours.js';
import { deckZByIndex } from './deckz.js';
import { disposeLabel, makeLabel } from './labels.js';
import { CrowdPoints } from './crowdpoints.js';

const CROUCHED = 0.5; // of the standing height, while interrupted (bracing against the motion)
const LABEL_LIFT = 0.35; // m above the head
const DETAILED_LIMIT = 200; // bodies drawn as capsules; beyond, discs (software GL: 1 us a triangle)

/// The palette colour (linear RGB triple) of an agent, in the capture's order of precedence.
export function bodyColour(palette, status, flags, group) {
  if (flags & Flag.AVATAR) return palette.avatar;
  switch (status) {
    case Status.WAITING: return palette.waiting;
    case Status.INTERRUPTED: return palette.interrupted;
    case Status.ARRIVED: return palette.arrived;
    default: {
      const groups = palette.groups?.length ? palette.groups : [[0.15, 0.35, 0.9]];
      return groups[(group ?? 0) % groups.length];
    }
  }
}

export class Bodies {
  constructor(scene, parent) {
    this.scene = scene;
    this.parent = parent;
    const radius = scene.body?.radius ?? 0.2;
    this.height = scene.body?.height ?? 1.75;
    this.geometry = new THREE.CapsuleGeometry(radius, Math.max(0.01, this.height - 2 * radius), 4, 12)
      .rotateX(Math.PI / 2)
      .translate(0, 0, this.height / 2);
    this.material = new THREE.MeshLambertMaterial({ flatShading: true });
    this.mesh = null;
    this.capacity = 0;
    this.groupOf = [];
    this.names = new Map(); // avatar agent id -> participant name
    this.labels = new Map(); // avatar agent id -> sprite
    this.colourCache = new Map();
    this.matrix = new THREE.Matrix4();
    this.hidden = new THREE.Matrix4().makeScale(0, 0, 0);
    this.crowd = new CrowdPoints(parent, 2.4 * radius);
  }

  setGroups(ofAgent) {
    this.groupOf = Array.isArray(ofAgent) ? ofAgent : [];
  }

  setParticipants(participants) {
    this.names.clear();
    for (const p of participants ?? []) if (p.avatar >= 0) this.names.set(p.avatar, p.name);
  }

  colour(rgb) {
    let c = this.colourCache.get(rgb);
    if (!c) {
      c = linearColour(rgb);
      this.colourCache.set(rgb, c);
    }
    return c;
  }

  ensureCapacity(count) {
    if (this.mesh && count <= this.capacity) return;
    if (this.mesh) {
      this.parent.remove(this.mesh);
      this.mesh.dispose();
    }
    this.capacity = Math.max(64, 2 ** Math.ceil(Math.log2(Math.max(1, count))));
    this.mesh = new THREE.InstancedMesh(this.geometry, this.material, this.capacity);
    this.mesh.name = 'bodies';
    this.mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    this.mesh.setColorAt(0, this.colour([1, 1, 1]));
    this.mesh.frustumCulled = false;
    this.parent.add(this.mesh);
  }

  update(frame) {
    const discs = frame.count > DETAILED_LIMIT;
    let detailed = frame.count;
    if (discs) {
      detailed = 0;
      for (let i = 0; i < frame.count; ++i) if (frame.flags[i] & Flag.AVATAR) ++detailed;
    }
    this.ensureCapacity(detailed);
    if (discs) this.crowd.begin(frame.count);
    else this.crowd.hide();
    const palette = this.scene.palette ?? {};
    const seen = new Set();
    let n = 0;
    for (let i = 0; i < frame.count; ++i) {
      const id = frame.id[i];
      const status = frame.status[i];
      const flags = frame.flags[i];
      const z = deckZByIndex(this.scene, frame.deck[i]);
      const rgb = bodyColour(palette, status, flags, this.groupOf[id]);
      if (discs && !(flags & Flag.AVATAR)) {
        if (status !== Status.REMOVED) {
          const chest = status === Status.INTERRUPTED ? CROUCHED * 0.6 : 0.6;
          this.crowd.add(frame.x[i], frame.y[i], z + chest * this.height, rgb);
        }
        continue;
      }
      if (status === Status.REMOVED) {
        this.mesh.setMatrixAt(n, this.hidden);
      } else {
        const squash = status === Status.INTERRUPTED && !(flags & Flag.AVATAR) ? CROUCHED : 1;
        this.matrix.makeScale(1, 1, squash).setPosition(frame.x[i], frame.y[i], z);
        this.mesh.setMatrixAt(n, this.matrix);
      }
      this.mesh.setColorAt(n, this.colour(rgb));
      ++n;
      if (flags & Flag.AVATAR && status !== Status.REMOVED) {
        seen.add(id);
        this.placeLabel(id, frame.x[i], frame.y[i], z);
      }
    }
    if (discs) this.crowd.end();
    this.mesh.count = n;
    this.mesh.instanceMatrix.needsUpdate = true;
    if (this.mesh.instanceColor) this.mesh.instanceColor.needsUpdate = true;
    for (const [id, sprite] of this.labels) if (!seen.has(id)) this.dropLabel(id, sprite);
  }

  placeLabel(id, x, y, z) {
    const name = this.names.get(id) ?? `avatar ${id}`;
    let sprite = this.labels.get(id);
    if (sprite && sprite.userData.text !== name) {
      this.dropLabel(id, sprite);
      sprite = null;
    }
    if (!sprite) {
      sprite = makeLabel(name);
      this.parent.add(sprite);
      this.labels.set(id, sprite);
    }
    sprite.position.set(x, y, z + this.height + LABEL_LIFT);
  }

  dropLabel(id, sprite) {
    this.parent.remove(sprite);
    disposeLabel(sprite);
    this.labels.delete(id);
  }
}
