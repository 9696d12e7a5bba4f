// Palette colours are linear RGB (render/scene/Palette.hpp); this is the one place that turns them
// into three.js colours, so every material and instance agrees with the capture.
import * as THREE from 'three';

export function linearColour(rgb, fallback = [1, 0, 1]) {
  const c = Array.isArray(rgb) && rgb.length >= 3 ? rgb : fallback;
  return new THREE.Color().setRGB(c[0], c[1], c[2], THREE.LinearSRGBColorSpace);
}
