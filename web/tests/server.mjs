// Starts `helixscan serve` on a free loopback port with a fresh --data directory for a test, and
// stops it again. The binary comes from HELIXSCAN_BIN (ctest sets it) or the release build.
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export function freePort() {
  return new Promise((resolve, reject) => {
    const probe = createServer();
    probe.unref();
    probe.on('error', reject);
    probe.listen(0, '127.0.0.1', () => {
      const { port } = probe.address();
      probe.close(() => resolve(port));
    });
  });
}

export async function startServer({ bin, extraArgs = [], infoHeaders = {}, timeoutMs = 20000 } = {}) {
  const dataDir = mkdtempSync(join(tmpdir(), 'helixscan-web-'));
  const port = await freePort();
  const args = ['serve', '--port', String(port), '--data', dataDir, ...extraArgs];
  const child = spawn(bin, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  let log = '';
  child.stdout.on('data', (d) => { log += d; });
  child.stderr.on('data', (d) => { log += d; });
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
  const base = `http://127.0.0.1:${port}`;
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    if (child.exitCode !== null) throw new Error(`helixscan serve exited with ${child.exitCode}:\n${log}`);
    try {
      const r = await fetch(`${base}/api/info`, { headers: infoHeaders });
      if (r.ok) break;
    } catch { /* not listening yet */ }
    if (Date.now() > deadline) { child.kill('SIGKILL'); throw new Error(`helixscan serve did not answer on ${base} within ${timeoutMs} ms:\n${log}`); }
    await new Promise((r) => setTimeout(r, 100));
  }
  return {
    base, port, dataDir, child, exited,
    log: () => log,
    async stop() {
      if (child.exitCode === null && child.signalCode === null) {
        child.kill('SIGTERM');
        const timer = setTimeout(() => child.kill('SIGKILL'), 5000);
        await exited;
        clearTimeout(timer);
      }
      rmSync(dataDir, { recursive: true, force: true });
    },
  };
}
