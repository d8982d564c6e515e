// A three.js view of a scan: points, mesh or both, with OrbitControls (orbit, zoom, pan). Renders on
// demand (when the camera moves or the content changes), so an idle page costs nothing.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

export class Viewer3D {
  constructor(container, { background = 0x10141a, pointSize = 2 } = {}) {
    this.container = container;
    // preserveDrawingBuffer keeps the last frame readable (screenshots, the tests' pixel check).
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(background);
    container.append(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(55, 1, 0.01, 500);
    this.camera.position.set(0, 2, -6);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.render());
    this.pointMaterial = new THREE.PointsMaterial({ size: pointSize, sizeAttenuation: false, vertexColors: true });
    this.meshMaterial = new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.DoubleSide });
    this.wireMaterial = new THREE.MeshBasicMaterial({ color: 0x000000, wireframe: true, transparent: true, opacity: 0.25 });
    this.group = new THREE.Group();
    this.scene.add(this.group);
    this.scene.add(new THREE.AxesHelper(0.5));  // the frame at the mirror centre: x red, y (up) green, z blue
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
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
    this.group.add(points);
    this.render();
    return points;
  }

  /** Adds a triangle mesh: positions Float32Array(v*3), indices Uint32Array(t*3), colours per vertex. */
  addMesh(positions, indices, colors, wireframe = false) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    geometry.setIndex(new THREE.BufferAttribute(indices, 1));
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
    this.controls.update();
    this.render();
  }
}
