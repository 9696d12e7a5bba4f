// The four ways to look: `follow` (behind my avatar), `first` (at its eyes, mouse-look), `overview`
// (orbit round the deck) and `top` (orthographic, straight down, ship x to the right). Follow and
// first person ride with the ship (placed in the ship frame); overview and top are world-fixed.
// `facing()` is the walking direction W means, a yaw in the ship frame.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

export const CAMERA_MODES = ['follow', 'first', 'overview', 'top'];

const FOLLOW_BACK = 6.0; // m behind the avatar
const FOLLOW_UP = 3.2; // m above its deck
const FOLLOW_LOOK_AT = 1.2; // m above its deck
const EYES = 1.6; // m above its deck
const TOP_MARGIN = 1.06; // the top view shows a little more than the bounds
const Z_UP = new THREE.Vector3(0, 0, 1);

function boundsOf(scene) {
  const b = scene.bounds ?? { min: [-10, -10, 0], max: [10, 10, 3] };
  return { min: new THREE.Vector3(...b.min), max: new THREE.Vector3(...b.max) };
}

export class CameraRig {
  constructor(scene, shipGroup, canvas) {
    this.ship = shipGroup;
    this.canvas = canvas;
    this.bounds = boundsOf(scene);
    this.deckZ = scene.decks?.[0]?.z ?? this.bounds.min.z;
    this.aspect = 1;
    this.yaw = 0; // rad, ship frame: +x
    this.lookPitch = 0; // rad, first person

    this.perspective = new THREE.PerspectiveCamera(60, 1, 0.05, 50000);
    this.perspective.up.copy(Z_UP);
    this.top = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 5000);
    this.top.up.set(0, 1, 0);

    const centre = this.bounds.min.clone().add(this.bounds.max).multiplyScalar(0.5);
    centre.z = this.deckZ;
    const size = this.bounds.max.clone().sub(this.bounds.min);
    const reach = Math.max(size.x, size.y, 10);
    this.perspective.position.set(centre.x - 0.9 * reach, centre.y, centre.z + 0.7 * reach);
    this.orbit = new OrbitControls(this.perspective, canvas);
    this.orbit.target.copy(centre);
    this.orbit.enableDamping = false;
    this.orbit.enabled = false;
    this.orbit.update();
    this.mode = 'overview';
  }

  setMode(mode) {
    if (!CAMERA_MODES.includes(mode)) return;
    if (this.mode === 'overview') this.overviewEye = this.perspective.position.clone();
    if (mode === 'overview' && this.overviewEye) this.perspective.position.copy(this.overviewEye);
    this.mode = mode;
    this.orbit.enabled = mode === 'overview';
    if (mode !== 'first' && document.pointerLockElement === this.canvas) document.exitPointerLock();
    this.lookPitch = 0;
  }

  get camera() {
    return this.mode === 'top' ? this.top : this.perspective;
  }

  /// Where clicks on the deck make sense (not in first person, where the mouse looks).
  get clicksGo() {
    return this.mode !== 'first';
  }

  /// Turns the view (follow and first person), from mouse movement in CSS pixels.
  turn(dx, dy) {
    if (this.mode !== 'follow' && this.mode !== 'first') return;
    this.yaw -= dx * 0.005;
    if (this.mode === 'first') this.lookPitch = THREE.MathUtils.clamp(this.lookPitch - dy * 0.004, -1.3, 1.3);
  }

  /// W's direction: yaw in the ship frame.
  facing() {
    if (this.mode !== 'overview') return this.yaw;
    const dir = this.orbit.target.clone().sub(this.perspective.position);
    dir.applyQuaternion(this.ship.quaternion.clone().invert());
    return Math.hypot(dir.x, dir.y) > 1e-6 ? Math.atan2(dir.y, dir.x) : this.yaw;
  }

  resize(width, height) {
    this.aspect = width / Math.max(1, height);
    this.perspective.aspect = this.aspect;
    this.perspective.updateProjectionMatrix();
    this.fitTop();
  }

  fitTop() {
    const { min, max } = this.bounds;
    const halfH = Math.max((max.y - min.y) / 2, (max.x - min.x) / 2 / this.aspect) * TOP_MARGIN;
    const halfW = halfH * this.aspect;
    Object.assign(this.top, { left: -halfW, right: halfW, top: halfH, bottom: -halfH });
    this.top.position.set((min.x + max.x) / 2, (min.y + max.y) / 2, max.z + 100);
    this.top.lookAt((min.x + max.x) / 2, (min.y + max.y) / 2, min.z);
    this.top.updateProjectionMatrix();
    this.top.updateMatrixWorld(true);
  }

  /// Places the active camera for this picture; `avatar` is {x, y} in the ship frame or null.
  update(avatar) {
    if (this.mode === 'follow' || this.mode === 'first') {
      const at = avatar ?? { x: this.orbit.target.x, y: this.orbit.target.y };
      let eye, target;
      if (this.mode === 'follow') {
        eye = new THREE.Vector3(at.x - FOLLOW_BACK * Math.cos(this.yaw), at.y - FOLLOW_BACK * Math.sin(this.yaw), this.deckZ + FOLLOW_UP);
        target = new THREE.Vector3(at.x, at.y, this.deckZ + FOLLOW_LOOK_AT);
      } else {
        eye = new THREE.Vector3(at.x, at.y, this.deckZ + EYES);
        const c = Math.cos(this.lookPitch);
        target = eye.clone().add(new THREE.Vector3(c * Math.cos(this.yaw), c * Math.sin(this.yaw), Math.sin(this.lookPitch)));
      }
      this.ship.updateMatrixWorld(true);
      this.perspective.position.copy(eye.applyMatrix4(this.ship.matrixWorld));
      this.perspective.up.copy(Z_UP).applyQuaternion(this.ship.quaternion);
      this.perspective.lookAt(target.applyMatrix4(this.ship.matrixWorld));
    } else if (this.mode === 'overview') {
      this.perspective.up.copy(Z_UP);
      this.orbit.update();
    }
    this.camera.updateMatrixWorld(true);
  }
}
