// WebXR: an "Enter VR" button where the browser offers immersive-vr. In VR the headset's camera
// hangs in a rig standing at my avatar's feet (facing where W walks); the head pose moves it
// within the rig. The XR space is y up, ours z up: the rig turns one into the other.
import * as THREE from 'three';
import { VRButton } from 'three/examples/jsm/webxr/VRButton.js';

export class VrRig {
  constructor(renderer, world) {
    this.renderer = renderer;
    renderer.xr.enabled = true;
    renderer.xr.setReferenceSpaceType('local-floor');
    this.dolly = new THREE.Group();
    this.dolly.name = 'vr rig';
    this.camera = new THREE.PerspectiveCamera(70, 1, 0.05, 50000);
    this.dolly.add(this.camera);
    world.add(this.dolly);
    this.yUpToZUp = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI / 2);
  }

  /// Adds the button to `container` only if immersive VR is there to enter.
  async offer(container) {
    if (!navigator.xr?.isSessionSupported) return false;
    const ok = await navigator.xr.isSessionSupported('immersive-vr').catch(() => false);
    if (ok) container.append(VRButton.createButton(this.renderer));
    return ok;
  }

  get presenting() {
    return this.renderer.xr.isPresenting;
  }

  /// Stands the rig at `feet` (ship frame {x, y, z}) facing `yaw`, riding with `ship`.
  place(ship, feet, yaw) {
    const at = new THREE.Vector3(feet.x, feet.y, feet.z).applyMatrix4(ship.matrixWorld);
    const turn = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 0, 1), yaw - Math.PI / 2);
    this.dolly.position.copy(at);
    this.dolly.quaternion.copy(ship.quaternion).multiply(turn).multiply(this.yUpToZUp);
    this.dolly.updateMatrixWorld(true);
  }
}
