// A name drawn above a body: a sprite with the text on a canvas texture, always facing the camera.
import * as THREE from 'three';

const HEIGHT = 0.45; // m, the label's height in the world

export function makeLabel(text) {
  const canvas = document.createElement('canvas');
  const ctx = canvas.getContext('2d');
  const font = '600 44px system-ui, sans-serif';
  ctx.font = font;
  const width = Math.ceil(ctx.measureText(text).width) + 24;
  canvas.width = width;
  canvas.height = 64;
  ctx.font = font;
  ctx.fillStyle = 'rgba(20, 24, 32, 0.75)';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.fillStyle = '#ffffff';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, 12, 34);
  const texture = new THREE.CanvasTexture(canvas);
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false }));
  sprite.scale.set((HEIGHT * canvas.width) / canvas.height, HEIGHT, 1);
  // Drawn above its anchor on the screen, so that from straight above it does not hide the body.
  sprite.center.set(0.5, -0.6);
  sprite.renderOrder = 10;
  sprite.userData.text = text;
  return sprite;
}

export function disposeLabel(sprite) {
  sprite.material.map.dispose();
  sprite.material.dispose();
}
