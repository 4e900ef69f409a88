/**
 * 360° equirectangular pictures (mono, 2:1): the scene drawn into a cube of
 * six 90° views at the eye (three.js CubeCamera into a half-float cube target,
 * linear light, before tone mapping, over a transparent clear), then one
 * full-screen pass that looks up every output pixel's direction in the cube,
 * applies the renderer's tone mapping and sRGB output and lays the result over
 * the scene's background colour as the flat frame's clear does — so a 360°
 * frame has the colours of a flat one. A transparent frame keeps the alpha
 * (premultiplied, as the canvas holds it).
 *
 * Directions (stated once, tested by the e2e render test): output pixel
 * (u, v) ∈ [0, 1]², u left to right, v top to bottom, has longitude
 * λ = (u − ½)·2π (positive to the right) and latitude φ = (½ − v)·π (positive
 * up); the direction is cos φ (sin λ·R + cos λ·F) + sin φ·U with U = world up
 * (+Y, the horizon stays level, as headsets expect), F = the shot camera's
 * view direction (towards the POI) projected on the horizontal plane, R = F × U.
 * So the POI is at the centre column, and at the latitude of its elevation.
 * Looking straight up or down, F falls back to the camera's own up vector
 * projected the same way.
 */
import * as THREE from 'three';

const VERTEX = /* glsl */ `
varying vec2 vUv;
void main() {
  vUv = uv;
  gl_Position = vec4(position.xy, 0.0, 1.0);
}`;

const FRAGMENT = /* glsl */ `
uniform samplerCube cube;
uniform mat3 basis;
uniform bool opaqueBackground;
uniform vec3 backgroundSrgb;
varying vec2 vUv;
#define PI 3.141592653589793
void main() {
  float lon = (vUv.x - 0.5) * 2.0 * PI;
  float lat = (vUv.y - 0.5) * PI; // vUv.y runs bottom to top
  vec3 local = vec3(cos(lat) * sin(lon), sin(lat), cos(lat) * cos(lon)); // (right, up, forward)
  vec4 texel = textureCube(cube, basis * local);
  // The cube holds the objects over a transparent clear, premultiplied by the filtering.
  gl_FragColor = vec4(texel.a > 0.0 ? texel.rgb / texel.a : vec3(0.0), 1.0);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
  // Like a flat frame: the background colour is not tone-mapped, edges blend in the output space.
  if (opaqueBackground) gl_FragColor = vec4(mix(backgroundSrgb, gl_FragColor.rgb, texel.a), 1.0);
  else gl_FragColor = vec4(gl_FragColor.rgb * texel.a, texel.a);
}`;

/** Below this length the view direction counts as vertical (looking straight up or down). */
const VERTICAL_VIEW_EPSILON = 1e-6;

/** The basis (R, U, F as columns) that maps (right, up, forward) to world directions for a camera orientation. */
export function equirectBasis(quaternion: THREE.Quaternion): THREE.Matrix3 {
  const up = new THREE.Vector3(0, 1, 0);
  const forward = new THREE.Vector3(0, 0, -1).applyQuaternion(quaternion).setY(0);
  if (forward.length() < VERTICAL_VIEW_EPSILON) forward.set(0, 1, 0).applyQuaternion(quaternion).setY(0); // straight up/down: the camera's up is horizontal
  forward.normalize();
  const right = new THREE.Vector3().crossVectors(forward, up).normalize();
  return new THREE.Matrix3().set(right.x, up.x, forward.x, right.y, up.y, forward.y, right.z, up.z, forward.z);
}

/** Cube face side for an output `width` px wide: at the equator a face pixel spans about one output pixel (90° = width / 4 px, tan's slope 1 at the centre → width / π). */
export function cubeFaceSize(width: number): number {
  return 8 * Math.ceil(width / Math.PI / 8);
}

export class EquirectPass {
  private readonly target: THREE.WebGLCubeRenderTarget;
  readonly cubeCamera: THREE.CubeCamera;
  private readonly material: THREE.ShaderMaterial;
  private readonly quad: THREE.Mesh;
  private readonly passScene = new THREE.Scene();
  private readonly passCamera = new THREE.Camera();

  constructor(readonly faceSize: number) {
    this.target = new THREE.WebGLCubeRenderTarget(faceSize, { type: THREE.HalfFloatType, generateMipmaps: false, minFilter: THREE.LinearFilter, magFilter: THREE.LinearFilter });
    this.cubeCamera = new THREE.CubeCamera(0.1, 1000, this.target);
    this.material = new THREE.ShaderMaterial({
      uniforms: { cube: { value: this.target.texture }, basis: { value: new THREE.Matrix3() }, opaqueBackground: { value: false }, backgroundSrgb: { value: new THREE.Vector3() } },
      vertexShader: VERTEX,
      fragmentShader: FRAGMENT,
      depthTest: false,
      depthWrite: false,
      transparent: false,
      blending: THREE.NoBlending,
    });
    this.quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), this.material);
    this.quad.frustumCulled = false;
    this.passScene.add(this.quad);
  }

  /** The six cameras of the cube (for near/far planes). */
  faces(): THREE.PerspectiveCamera[] {
    return this.cubeCamera.children as THREE.PerspectiveCamera[];
  }

  /**
   * Draws `scene` from `eye` into the cube, then the equirectangular picture oriented by
   * `quaternion` (the shot camera's) onto the renderer's canvas. `near`/`far` bound the cube's views.
   */
  render(renderer: THREE.WebGLRenderer, scene: THREE.Scene, eye: THREE.Vector3, quaternion: THREE.Quaternion, near: number, far: number): void {
    for (const face of this.faces()) {
      face.near = near;
      face.far = far;
      face.updateProjectionMatrix();
    }
    this.cubeCamera.position.copy(eye);
    this.cubeCamera.updateMatrixWorld(true);
    // A colour background is added by the pass (as a flat frame clears to it); other backgrounds (sky textures) are drawn in the cube.
    const background = scene.background;
    const colour = background instanceof THREE.Color ? background : null;
    const uniforms = this.material.uniforms;
    uniforms.opaqueBackground!.value = colour !== null;
    if (colour) {
      const srgb = colour.getRGB({ r: 0, g: 0, b: 0 }, THREE.SRGBColorSpace);
      (uniforms.backgroundSrgb!.value as THREE.Vector3).set(srgb.r, srgb.g, srgb.b);
    }
    const clearColour = renderer.getClearColor(new THREE.Color());
    const clearAlpha = renderer.getClearAlpha();
    try {
      if (colour) scene.background = null;
      renderer.setClearColor(0x000000, 0);
      this.cubeCamera.update(renderer, scene);
    } finally {
      scene.background = background;
      renderer.setClearColor(clearColour, clearAlpha);
    }
    uniforms.basis!.value = equirectBasis(quaternion);
    renderer.setRenderTarget(null);
    renderer.render(this.passScene, this.passCamera);
  }

  dispose(): void {
    this.target.dispose();
    this.material.dispose();
    this.quad.geometry.dispose();
  }
}
