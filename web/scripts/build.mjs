// Copies the page (src/) and the vendored npm modules into dist/, which `helixscan serve` serves.
// No bundler: the page is plain ES modules and an import map, so "build" is a copy. The vendor
// files come only from node_modules (pinned by package-lock.json), never from a CDN.
import { cpSync, existsSync, mkdirSync, rmSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const web = join(dirname(fileURLToPath(import.meta.url)), '..');
const dist = process.argv[2] ? resolve(process.argv[2]) : join(web, 'dist');
const nm = join(web, 'node_modules');

// [source under node_modules, destination under dist/vendor]
const vendor = [
  ['three/build/three.module.js', 'three/three.module.js'],
  ['three/build/three.core.js', 'three/three.core.js'],
  ['three/examples/jsm/controls/OrbitControls.js', 'three/addons/controls/OrbitControls.js'],
  ['three/LICENSE', 'three/LICENSE'],
  ['uplot/dist/uPlot.esm.js', 'uplot/uPlot.esm.js'],
  ['uplot/dist/uPlot.min.css', 'uplot/uPlot.min.css'],
  ['uplot/LICENSE', 'uplot/LICENSE'],
];

for (const [from] of vendor) {
  if (!existsSync(join(nm, from))) {
    console.error(`build: ${join(nm, from)} is missing; run \`npm ci\` in ${web} first`);
    process.exit(1);
  }
}
rmSync(dist, { recursive: true, force: true });
mkdirSync(join(dist, 'vendor'), { recursive: true });
cpSync(join(web, 'src'), dist, { recursive: true });
for (const [from, to] of vendor) {
  mkdirSync(dirname(join(dist, 'vendor', to)), { recursive: true });
  cpSync(join(nm, from), join(dist, 'vendor', to));
}
console.error(`build: page and ${vendor.length} vendor files in ${dist}`);
