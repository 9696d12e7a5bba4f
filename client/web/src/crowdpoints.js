// Large crowds as one point each: a round disc of a body's width at its chest, in its palette
// colour. A software renderer (SwiftShader, llvmpipe) spends about a microsecond on every triangle,
// so 2,000 capsules of 80 triangles would cost 150 ms a picture; 2,000 points cost about 1 ms.
import * as THREE from 'three';

const VERTEX = /* glsl */ `
  attribute vec3 color;
  uniform float uDiameter;    // m
  uniform float uHalfHeight;  // drawing buffer pixels
  varying vec3 vColor;
  void main() {
    vColor = color;
    vec4 clip = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
    gl_Position = clip;
    // A world-sized disc for a perspective camera (w = depth) and an orthographic one (w = 1).
    gl_PointSize = max(2.0, uDiameter * projectionMatrix[1][1] * uHalfHeight / clip.w);
  }`;

const FRAGMENT = /* glsl */ `
  varying vec3 vColor;
  void main() {
    vec2 d = gl_PointCoord - vec2(0.5);
    if (dot(d, d) > 0.25) discard;
    gl_FragColor = vec4(vColor, 1.0);  // linear, as the page draws everything (colours.js)
  }`;

export class CrowdPoints {
  constructor(parent, diameter) {
    this.parent = parent;
    this.diameter = diameter;
    this.capacity = 0;
    this.points = null;
    this.size = new THREE.Vector2();
  }

  ensureCapacity(count) {
    if (this.points && count <= this.capacity) return;
    if (this.points) {
      this.parent.remove(this.points);
      this.points.geometry.dispose();
    }
    this.capacity = Math.max(256, 2 ** Math.ceil(Math.log2(Math.max(1, count))));
    const geometry = new THREE.BufferGeometry();
    this.position = new Float32Array(3 * this.capacity);
    this.colour = new Float32Array(3 * this.capacity);
    geometry.setAttribute('position', new THREE.BufferAttribute(this.position, 3).setUsage(THREE.DynamicDrawUsage));
    geometry.setAttribute('color', new THREE.BufferAttribute(this.colour, 3).setUsage(THREE.DynamicDrawUsage));
    this.material ??= new THREE.ShaderMaterial({
      vertexShader: VERTEX,
      fragmentShader: FRAGMENT,
      uniforms: { uDiameter: { value: this.diameter }, uHalfHeight: { value: 360 } },
    });
    this.points = new THREE.Points(geometry, this.material);
    this.points.name = 'crowd-points';
    this.points.frustumCulled = false;
    this.points.onBeforeRender = (renderer) => {
      renderer.getDrawingBufferSize(this.size);
      this.material.uniforms.uHalfHeight.value = this.size.y / 2;
    };
    this.parent.add(this.points);
  }

  /// Starts a frame of at most `count` points.
  begin(count) {
    this.ensureCapacity(count);
    this.used = 0;
  }

  /// A point at (x, y, z), m, of linear colour `rgb`.
  add(x, y, z, rgb) {
    const k = 3 * this.used++;
    this.position[k] = x;
    this.position[k + 1] = y;
    this.position[k + 2] = z;
    this.colour[k] = rgb[0];
    this.colour[k + 1] = rgb[1];
    this.colour[k + 2] = rgb[2];
  }

  end() {
    const g = this.points.geometry;
    g.setDrawRange(0, this.used);
    g.attributes.position.needsUpdate = true;
    g.attributes.color.needsUpdate = true;
    this.points.visible = this.used > 0;
  }

  hide() {
    if (this.points) this.points.visible = false;
  }
}
