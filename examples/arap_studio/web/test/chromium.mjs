// Launches Debian's chromium headless for the studio's browser tests and benchmark (puppeteer-core:
// it drives an installed browser and never downloads one).
import fs from 'fs';
import os from 'os';
import path from 'path';
import puppeteer from 'puppeteer-core';

export const CHROMIUM = process.env.ARAP_CHROMIUM || '/usr/bin/chromium';

// WebGL2 comes from SwiftShader here (no GPU): --enable-unsafe-swiftshader lets chromium use it for
// WebGL (without it the context fails). The rest keeps the browser off the network and quiet.
export const FLAGS = [
  '--headless=new', '--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
  '--disable-quic', '--disable-default-apps', '--disable-extensions', '--mute-audio', '--no-default-browser-check',
  '--disable-features=Translate,MediaRouter,OptimizationHints', '--metrics-recording-only',
  '--disable-renderer-backgrounding', '--disable-background-timer-throttling', '--disable-backgrounding-occluded-windows',
];

export async function launch({ width = 1280, height = 800, protocolTimeout = 120000 } = {}) {
  if (!fs.existsSync(CHROMIUM)) throw new Error(`${CHROMIUM} is missing: apt-get install chromium (scripts/install_dependencies.sh does)`);
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'arap-studio-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: CHROMIUM,
    headless: true,
    userDataDir,
    args: [...FLAGS, `--window-size=${width},${height}`],
    defaultViewport: { width, height, deviceScaleFactor: 1 },
    protocolTimeout,
  });
  const close = async () => {
    await browser.close().catch(() => {});
    fs.rmSync(userDataDir, { recursive: true, force: true });
  };
  return { browser, close };
}
