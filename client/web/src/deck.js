// The still geometry from /api/decks.glb: decks, walls, stairs and hull, lit as the capture lights
// them (flat, by vertex colour). The deck mesh is also what clicks are cast on.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const Y_UP_TO_Z_UP = new THREE.Matrix4().makeRotationX(Math.PI / 2);

function boxError(box, bounds) {
  if (!bounds) return 0;
  let e = 0;
  const axes = ['x', 'y', 'z'];
  axes.forEach((a, i) => {
    e += Math.abs(box.min[a] - bounds.min[i]) + Math.abs(box.max[a] - bounds.max[i]);
  });
  return e;
}

// glTF is y up by its spec, our frames are z up: the file may be either (the protocol does not
// say), so take whichever reading matches the scene's bounds.
function orientToScene(root, bounds) {
  root.updateMatrixWorld(true);
  const asIs = new THREE.Box3().setFromObject(root);
  const turned = asIs.clone().applyMatrix4(Y_UP_TO_Z_UP);
  if (boxError(turned, bounds) < boxError(asIs, bounds)) {
    root.applyMatrix4(Y_UP_TO_Z_UP);
    root.updateMatrixWorld(true);
  }
}

export async function loadDeck(url, bounds) {
  const gltf = await new GLTFLoader().loadAsync(url);
  const root = gltf.scene;
  const meshes = [];
  root.traverse((o) => {
    if (!o.isMesh) return;
    o.material = new THREE.MeshLambertMaterial({
      vertexColors: !!o.geometry.getAttribute('color'),
      flatShading: true,
      side: THREE.DoubleSide,
    });
    meshes.push(o);
  });
  orientToScene(root, bounds);
  root.name = 'decks';
  return { root, meshes };
}
