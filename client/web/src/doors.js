// The scene's doors as the capture draws them: a closed door is a leaf across the doorway, an open
// one a flat sill; a hazard zone given as a polygon is drawn as its outline. Their state comes from the scene at the start and from door events after.
import * as THREE from 'three';
import { linearColour } from './colours.js';
import { deckZById } from './deckz.js';

const LEAF_HEIGHT = 2.1; // m
const SILL_HEIGHT = 0.04; // m

export class Doors {
  constructor(scene, parent) {
    this.open = new Map();
    this.meshes = new Map();
    const unitBox = new THREE.BoxGeometry(1, 1, 1).translate(0.5, 0.5, 0.5);
    const openMaterial = new THREE.MeshLambertMaterial({ color: linearColour(scene.palette?.door_open, [0.2, 0.7, 0.3]) });
    const closedMaterial = new THREE.MeshLambertMaterial({ color: linearColour(scene.palette?.door_closed, [0.55, 0.12, 0.1]) });
    this.materials = { open: openMaterial, closed: closedMaterial };
    for (const d of scene.doors ?? []) {
      // A hazard zone given as a polygon is its outline extruded, in place (a box: the unit box).
      const polygon = (d.outline ?? []).length >= 3;
      const geometry = polygon
        ? new THREE.ExtrudeGeometry(new THREE.Shape(d.outline.map(([x, y]) => new THREE.Vector2(x, y))), { depth: 1, bevelEnabled: false })
        : unitBox;
      const mesh = new THREE.Mesh(geometry, closedMaterial);
      mesh.name = `door ${d.name}`;
      mesh.userData.door = d.name;
      mesh.userData.extent = { min: d.min, max: d.max, z: deckZById(scene, d.deck), polygon };
      parent.add(mesh);
      this.meshes.set(d.name, mesh);
      this.setOpen(d.name, !!d.open);
    }
  }

  setOpen(name, open) {
    const mesh = this.meshes.get(name);
    if (!mesh) return;
    this.open.set(name, open);
    const { min, max, z, polygon } = mesh.userData.extent;
    const height = open ? SILL_HEIGHT : LEAF_HEIGHT;
    if (polygon) {
      mesh.position.set(0, 0, z);
      mesh.scale.set(1, 1, height);
    } else {
      mesh.position.set(min[0], min[1], z);
      mesh.scale.set(max[0] - min[0], max[1] - min[1], height);
    }
    mesh.material = open ? this.materials.open : this.materials.closed;
  }

  isOpen(name) {
    return this.open.get(name) === true;
  }

  /// The door hit by `raycaster`, or null.
  pick(raycaster) {
    const hits = raycaster.intersectObjects([...this.meshes.values()], false);
    return hits.length ? hits[0].object.userData.door : null;
  }

  /// The middle of a door's doorway at half the leaf's height, ship frame.
  centre(name) {
    const mesh = this.meshes.get(name);
    if (!mesh) return null;
    const { min, max, z } = mesh.userData.extent;
    return { x: (min[0] + max[0]) / 2, y: (min[1] + max[1]) / 2, z: z + (this.isOpen(name) ? SILL_HEIGHT : LEAF_HEIGHT) / 2 };
  }
}
