// A three.js view of a scan: points, mesh or both, with OrbitControls (orbit, zoom, pan). Renders on
// demand (when the camera moves or the content changes), so an idle page costs nothing.
// Surfaces are lit (vertex normals, a light that rides with the camera, so the side looked at is
// always lit); points keep their size in metres (size attenuation) and get eye-dome lighting
// (edl.js). A large cloud is drawn decimated while the camera moves (every k-th point, at most
// MOVING_POINTS), the full cloud once it rests.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { EyeDomePass } from './edl.js';

export const MOVING_POINTS = 250000;

export class Viewer3D {
  constructor(container, { background = 0x10141a, pointSize = 2, edl = true } = {}) {
    this.container = container;
    this.pointSizePx = pointSize;
    // preserveDrawingBuffer keeps the last frame readable (screenshots, the tests' pixel check).
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(background);
    container.append(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(55, 1, 0.01, 500);
    this.camera.position.set(0, 2, -6);
    // The key light is a child of the camera: it follows every orbit. A dim sky/ground light
    // keeps faces turned away readable.
    const key = new THREE.DirectionalLight(0xffffff, 2.2);
    key.position.set(0.3, 0.6, 1);  // above and beside the eye, in camera space
    key.target.position.set(0, 0, -1);
    this.camera.add(key, key.target);
    this.scene.add(this.camera);
    this.scene.add(new THREE.HemisphereLight(0xdde6ff, 0x30281e, 0.7));
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.render());
    this.controls.addEventListener('start', () => this.setMoving(true));
    this.controls.addEventListener('end', () => this.setMoving(false));
    this.pointMaterial = new THREE.PointsMaterial({ size: 0.01, sizeAttenuation: true, vertexColors: true });
    this.meshMaterial = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide });
    this.wireMaterial = new THREE.MeshBasicMaterial({ color: 0x000000, wireframe: true, transparent: true, opacity: 0.25 });
    this.edl = edl ? new EyeDomePass() : null;
    this.group = new THREE.Group();
    this.scene.add(this.group);
    this.scene.add(new THREE.AxesHelper(0.5));  // the frame at the mirror centre: x red, y (up) green, z blue
    this.moving = false;
    this.frameMs = NaN;
    this.onFrame = null;
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    const ratio = this.renderer.getPixelRatio();
    this.edl?.setSize(Math.round(w * ratio), Math.round(h * ratio));
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    const t0 = performance.now();
    if (this.edl) this.edl.render(this.renderer, this.scene, this.camera);
    else this.renderer.render(this.scene, this.camera);
    this.frameMs = performance.now() - t0;
    this.onFrame?.(this);
  }

  /** Counts of what is drawn now: {points, triangles}. */
  counts() {
    let points = 0;
    let triangles = 0;
    for (const child of this.group.children) {
      if (!child.visible) continue;
      if (child.isPoints) points += (child.geometry.index ?? child.geometry.attributes.position).count;
      else if (child.isMesh && child.material !== this.wireMaterial) triangles += (child.geometry.index?.count ?? 0) / 3;
    }
    return { points, triangles };
  }

  setMoving(moving) {
    this.moving = moving;
    for (const child of this.group.children) {
      if (child.userData.decimated) child.visible = moving;
      if (child.userData.full) child.visible = !moving || !child.userData.full.hasDecimated;
    }
    this.render();
  }

  clear() {
    for (const child of [...this.group.children]) {
      this.group.remove(child);
      child.geometry?.dispose();
    }
    this.render();
  }

  /** Adds points: positions Float32Array(n*3) in metres, colours Float32Array(n*3). Returns the object. */
  addPoints(positions, colors) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    const points = new THREE.Points(geometry, this.pointMaterial);
    const n = positions.length / 3;
    points.userData.full = { hasDecimated: n > MOVING_POINTS };
    this.group.add(points);
    if (n > MOVING_POINTS) {
      // Every k-th point as an index over the same buffers: no copy of the positions.
      const step = Math.ceil(n / MOVING_POINTS);
      const index = new Uint32Array(Math.ceil(n / step));
      for (let i = 0, j = 0; i < n; i += step, ++j) index[j] = i;
      const coarse = new THREE.BufferGeometry();
      coarse.setAttribute('position', geometry.attributes.position);
      coarse.setAttribute('color', geometry.attributes.color);
      coarse.setIndex(new THREE.BufferAttribute(index, 1));
      const decimated = new THREE.Points(coarse, this.pointMaterial);
      decimated.userData.decimated = true;
      decimated.visible = this.moving;
      points.visible = !this.moving;
      this.group.add(decimated);
    }
    this.render();
    return points;
  }

  /** Adds a triangle mesh: positions Float32Array(v*3), indices Uint32Array(t*3), colours per vertex. */
  addMesh(positions, indices, colors, wireframe = false) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    geometry.setIndex(new THREE.BufferAttribute(indices, 1));
    geometry.computeVertexNormals();  // smooth shading from the faces around each vertex
    const mesh = new THREE.Mesh(geometry, this.meshMaterial);
    this.group.add(mesh);
    if (wireframe) this.group.add(new THREE.Mesh(geometry, this.wireMaterial));
    this.render();
    return mesh;
  }

  /** Puts the camera behind the sensor looking at the content's bounding box. */
  frame() {
    const box = new THREE.Box3().setFromObject(this.group);
    if (box.isEmpty()) return;
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3()).length() || 1;
    this.controls.target.copy(centre);
    // The sensor sits at the origin looking outwards; view from slightly above and behind it.
    const dir = centre.clone().setY(0);
    if (dir.lengthSq() < 1e-6) dir.set(1, 0, 0);
    dir.normalize();
    this.camera.position.copy(centre).addScaledVector(dir, -0.9 * size).add(new THREE.Vector3(0, 0.35 * size, 0));
    this.camera.near = size / 1000;
    this.camera.far = size * 20;
    this.camera.updateProjectionMatrix();
    this.fitPointSize(size);
    this.controls.update();
    this.render();
  }

  /**
   * Point size in metres such that, seen from the framing distance, a point is about
   * `pointSizePx` pixels: near points grow, far ones shrink (size attenuation).
   */
  fitPointSize(sceneSize) {
    // three.js draws an attenuated point size × (canvas height / 2) / depth pixels.
    const h = Math.max(1, this.container.clientHeight);
    const distance = sceneSize;  // ≈ the framing distance above
    this.pointMaterial.size = (this.pointSizePx * 2 * distance) / h;
  }
}
