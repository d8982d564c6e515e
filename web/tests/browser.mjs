// Launches Debian's chromium headless through playwright-core (no browser download: the system
// binary, with the background services that would reach the network switched off).
import { chromium } from 'playwright-core';

export const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage',
  '--disable-background-networking', '--disable-background-timer-throttling',
  '--disable-backgrounding-occluded-windows', '--disable-renderer-backgrounding',
  '--disable-component-update', '--disable-default-apps', '--disable-domain-reliability',
  '--disable-sync', '--disable-client-side-phishing-detection', '--no-first-run',
  '--metrics-recording-only', '--no-default-browser-check', '--safebrowsing-disable-auto-update',
  '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
];

export function launch(executablePath = process.env.CHROMIUM || '/usr/bin/chromium') {
  return chromium.launch({ executablePath, headless: true, args: CHROMIUM_ARGS });
}
