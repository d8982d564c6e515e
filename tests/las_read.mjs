// An independent LAS reader for the tests: loaders.gl's LAZRsLoader (npm @loaders.gl/las, installed
// by `npm ci` in web/; its laz-rs decoder reads LAS 1.4, the laz-perf one behind LASLoader stops at
// 1.3) reads FILE.las and prints what it found as JSON on stdout:
// {"count", "version", "format", "scale", "offset", "mins", "maxs", "position": [x, y, z, …] (m),
//  "intensity": […], "classification": […]}.
// Usage: node tests/las_read.mjs WEB_DIR FILE.las
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [webDir, file] = process.argv.slice(2);
const modules = join(webDir, 'node_modules', '@loaders.gl');
const load = (path) => import(pathToFileURL(join(modules, path)).href);
const { parse } = await load('core/dist/index.js');
const { LAZRsLoader } = await load('las/dist/index.js');
// The decoder's WebAssembly is fetched from beside its module, which node's fetch cannot do for a
// file: URL; given its bytes once, the loader's own initialisation finds it ready.
const wasmDir = join(modules, 'las/dist/libs/laz-rs-wasm');
const { default: initWasm } = await load('las/dist/libs/laz-rs-wasm/laz_rs_wasm.js');
await initWasm({ module_or_path: readFileSync(join(wasmDir, 'laz_rs_wasm_bg.wasm')) });

const bytes = readFileSync(file);
const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const mesh = await parse(buffer, LAZRsLoader, { las: { fp64: true, skip: 1 }, worker: false });
const h = mesh.loaderData;
const out = {
  count: mesh.header.vertexCount,
  version: h.versionAsString,
  format: h.pointsFormatId,
  scale: Array.from(h.scale),
  offset: Array.from(h.offset),
  mins: Array.from(h.mins),
  maxs: Array.from(h.maxs),
  position: Array.from(mesh.attributes.POSITION.value),
  intensity: Array.from(mesh.attributes.intensity.value),
  classification: Array.from(mesh.attributes.classification.value),
};
process.stdout.write(JSON.stringify(out));
