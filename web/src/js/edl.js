// Eye-dome lighting (Boucheny 2009, as Potree and CloudCompare use it): a screen-space pass that
// darkens each pixel by how much nearer its neighbours are, in log depth, so the silhouettes and
// the relief of a point cloud read at a glance without normals. The scene is drawn into a target
// with a depth texture; this pass shades its colour by the depth around each pixel.
import * as THREE from 'three';

const vertexShader = /* glsl */`
  varying vec2 vUv;
  void main() { vUv = uv; gl_Position = vec4(position.xy, 0.0, 1.0); }`;

const fragmentShader = /* glsl */`
  uniform sampler2D tColor;
  uniform sampler2D tDepth;
  uniform vec2 texel;
  uniform float near;
  uniform float far;
  uniform float strength;
  uniform float radius;
  varying vec2 vUv;

  // log2 of the view-space distance of a perspective depth-buffer value.
  float logDepth(vec2 uv) {
    float z = texture2D(tDepth, uv).x;
    if (z >= 1.0) return 0.0;  // background
    float ndc = z * 2.0 - 1.0;
    return log2((2.0 * near * far) / (far + near - ndc * (far - near)));
  }

  void main() {
    vec4 colour = texture2D(tColor, vUv);
    float here = logDepth(vUv);
    if (here == 0.0) { gl_FragColor = colour; }
    else {
      float sum = 0.0;
      for (int i = 0; i < 8; ++i) {
        float a = float(i) * 0.78539816;  // 8 neighbours around the pixel
        vec2 offset = vec2(cos(a), sin(a)) * radius * texel;
        float there = logDepth(vUv + offset);
        if (there != 0.0) sum += max(0.0, here - there);  // background neighbours add nothing
      }
      float shade = exp(-sum / 8.0 * 300.0 * strength);
      gl_FragColor = vec4(colour.rgb * shade, colour.a);
    }
    #include <colorspace_fragment>
  }`;

export class EyeDomePass {
  constructor({ strength = 0.4, radius = 1.4 } = {}) {
    this.target = new THREE.WebGLRenderTarget(1, 1, { depthTexture: new THREE.DepthTexture(1, 1), samples: 0 });
    this.material = new THREE.ShaderMaterial({
      vertexShader, fragmentShader, depthTest: false, depthWrite: false,
      uniforms: {
        tColor: { value: this.target.texture }, tDepth: { value: this.target.depthTexture },
        texel: { value: new THREE.Vector2(1, 1) }, near: { value: 0.1 }, far: { value: 100 },
        strength: { value: strength }, radius: { value: radius },
      },
    });
    this.quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), this.material);
    this.quad.frustumCulled = false;
    this.scene = new THREE.Scene();
    this.scene.add(this.quad);
    this.camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
  }

  setSize(width, height) {
    this.target.setSize(width, height);
    this.material.uniforms.texel.value.set(1 / width, 1 / height);
  }

  /** Draws `scene` through the pass onto the canvas. */
  render(renderer, scene, camera) {
    this.material.uniforms.near.value = camera.near;
    this.material.uniforms.far.value = camera.far;
    renderer.setRenderTarget(this.target);
    renderer.render(scene, camera);
    renderer.setRenderTarget(null);
    renderer.render(this.scene, this.camera);
  }
}
