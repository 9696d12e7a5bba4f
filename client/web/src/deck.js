// The still geometry from /api/decks.glb: decks, walls, stairs and hull, lit as the capture lights
// them (flat, by vertex colour). Its coordinates are the ship frame, z up (not glTF's y up), so it
// goes into the ship's group as it is. The deck mesh is also what clicks are cast on.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

export async function loadDeck(url) {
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
  root.name = 'decks';
  return { root, meshes };
}
