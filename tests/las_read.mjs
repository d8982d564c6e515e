// An independent LAS reader for the tests: loaders.gl's LASLoader (npm @loaders.gl/las, installed
// by `npm ci` in web/) reads FILE.las and prints what it found as JSON on stdout:
// {"count", "version", "format", "scale", "offset", "mins", "maxs", "position": [x, y, z, …] (m),
//  "intensity": […], "classification": […]}.
// Usage: node tests/las_read.mjs WEB_DIR FILE.las
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';

const [webDir, file] = process.argv.slice(2);
const require = createRequire(join(webDir, 'package.json'));
const { parse } = require('@loaders.gl/core');
const { LASLoader } = require('@loaders.gl/las');

const bytes = readFileSync(file);
const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const mesh = await parse(buffer, LASLoader, { las: { fp64: true, skip: 1 }, worker: false });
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
