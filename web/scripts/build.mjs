// Copies the page (src/) and the vendored npm modules into dist/, which `helixscan serve` serves.
// No bundler: the page is plain ES modules and an import map, so "build" is a copy, plus two
// steps that make the page load fast (issue 18):
// - each vendor package lands in vendor/NAME-VERSION-HASH/ (HASH: of the files copied), and the
//   page's references are rewritten to it, so the server may let browsers keep it for a year;
// - every text file is compressed here once, brotli (FILE.br) and gzip (FILE.gz) beside it, which
//   the server sends as they are when the browser accepts them (nothing is compressed per request).
// The vendor files come only from node_modules (pinned by package-lock.json), never from a CDN.
import { createHash } from 'node:crypto';
import { cpSync, existsSync, mkdirSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { dirname, extname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { brotliCompressSync, constants, gzipSync } from 'node:zlib';

const web = join(dirname(fileURLToPath(import.meta.url)), '..');
const dist = process.argv[2] ? resolve(process.argv[2]) : join(web, 'dist');
const nm = join(web, 'node_modules');

// package → [[source under node_modules/package, destination under its vendor directory]]
const vendor = {
  three: [
    ['build/three.module.js', 'three.module.js'],
    ['build/three.core.js', 'three.core.js'],
    ['examples/jsm/controls/OrbitControls.js', 'addons/controls/OrbitControls.js'],
    ['LICENSE', 'LICENSE'],
  ],
  uplot: [
    ['dist/uPlot.esm.js', 'uPlot.esm.js'],
    ['dist/uPlot.min.css', 'uPlot.min.css'],
    ['LICENSE', 'LICENSE'],
  ],
};

// Below this a compressed copy saves less than its extra request header costs.
const MIN_COMPRESS_BYTES = 512;
const COMPRESSIBLE = new Set(['.html', '.js', '.mjs', '.css', '.json', '.svg', '.txt', '']);

for (const [pkg, files] of Object.entries(vendor)) {
  for (const [from] of files) {
    if (!existsSync(join(nm, pkg, from))) {
      console.error(`build: ${join(nm, pkg, from)} is missing; run \`npm ci\` in ${web} first`);
      process.exit(1);
    }
  }
}
rmSync(dist, { recursive: true, force: true });
mkdirSync(join(dist, 'vendor'), { recursive: true });
cpSync(join(web, 'src'), dist, { recursive: true });

/** The vendor directory name of `pkg`: its pinned version and a hash of the files copied. */
function versionedName(pkg, files) {
  const { version } = JSON.parse(readFileSync(join(nm, pkg, 'package.json'), 'utf8'));
  const hash = createHash('sha256');
  for (const [from] of files) hash.update(readFileSync(join(nm, pkg, from)));
  return `${pkg}-${version}-${hash.digest('hex').slice(0, 10)}`;
}

let copied = 0;
const renamed = {};
for (const [pkg, files] of Object.entries(vendor)) {
  const dir = versionedName(pkg, files);
  renamed[pkg] = dir;
  for (const [from, to] of files) {
    mkdirSync(dirname(join(dist, 'vendor', dir, to)), { recursive: true });
    cpSync(join(nm, pkg, from), join(dist, 'vendor', dir, to));
    copied += 1;
  }
}

// The page names vendor/PACKAGE/…; point it at the versioned directories.
const indexPath = join(dist, 'index.html');
let index = readFileSync(indexPath, 'utf8');
for (const [pkg, dir] of Object.entries(renamed)) index = index.replaceAll(`vendor/${pkg}/`, `vendor/${dir}/`);
writeFileSync(indexPath, index);

function* walk(dir) {
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) yield* walk(p);
    else yield p;
  }
}

let compressed = 0;
for (const file of [...walk(dist)]) {
  if (!COMPRESSIBLE.has(extname(file))) continue;
  const bytes = readFileSync(file);
  if (bytes.length < MIN_COMPRESS_BYTES) continue;
  writeFileSync(`${file}.br`, brotliCompressSync(bytes, {
    params: { [constants.BROTLI_PARAM_QUALITY]: constants.BROTLI_MAX_QUALITY, [constants.BROTLI_PARAM_SIZE_HINT]: bytes.length },
  }));
  writeFileSync(`${file}.gz`, gzipSync(bytes, { level: 9 }));
  compressed += 1;
}
console.error(`build: page and ${copied} vendor files in ${dist} (${Object.values(renamed).join(', ')}); ${compressed} files compressed (.br, .gz)`);
