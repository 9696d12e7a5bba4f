// The three.js world: renderer, sky, lights, the world-fixed sea and the ship's group, which holds
// everything that moves with the ship (deck, doors, areas, bodies). World and ship frames are
// z up, as the scene's; the ship group's transform is the ship's motion (ship.js).
import * as THREE from 'three';
import { linearColour } from './colours.js';

// The capture's lighting (render/gl/Renderer.cpp): colour * (0.45 + 0.55 |n . L|), written into
// the picture without an sRGB encoding. three's Lambert BRDF divides by pi, so the lights carry
// pi to give the same figures; the output stays linear so that a pixel equals the capture's.
const SUN_DIRECTION = new THREE.Vector3(0.35, 0.25, 0.9).normalize();
const AMBIENT = 0.45;
const SUN = 0.55;

/// The GPU's name, from a throwaway context (the real one's options depend on it).
function gpuName() {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return '';
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = `${gl.getParameter(gl.RENDERER)} ${info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : ''}`.trim();
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return name;
}

export function createSceneView(canvas, scene) {
  const gpu = gpuName();
  // Multisampling halves the frame rate of a software renderer (SwiftShader, llvmpipe): not there.
  const software = /swiftshader|llvmpipe|software/i.test(gpu);
  // preserveDrawingBuffer: the picture can be read back after it is shown (tests, screenshots).
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: !software, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  renderer.toneMapping = THREE.NoToneMapping;
  renderer.setClearColor(linearColour(scene.palette?.sky, [0.78, 0.86, 0.94]), 1);

  const world = new THREE.Scene();
  world.add(new THREE.AmbientLight(0xffffff, AMBIENT * Math.PI));
  const sun = new THREE.DirectionalLight(0xffffff, SUN * Math.PI);
  sun.position.copy(SUN_DIRECTION);
  world.add(sun, sun.target);

  const sea = new THREE.Mesh(
    new THREE.PlaneGeometry(40000, 40000),
    new THREE.MeshLambertMaterial({ color: linearColour(scene.palette?.sea, [0.1, 0.3, 0.5]) }),
  );
  sea.name = 'sea';
  world.add(sea);

  const ship = new THREE.Group();
  ship.name = 'ship';
  world.add(ship);

  function resize() {
    const w = canvas.clientWidth || window.innerWidth;
    const h = canvas.clientHeight || window.innerHeight;
    renderer.setSize(w, h, false);
    return { width: w, height: h };
  }

  return { renderer, world, ship, sea, resize, gpu };
}
