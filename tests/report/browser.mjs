// Opens a report.html in headless Chromium (Debian's, /usr/bin/chromium, or
// FLOTILLA_CHROMIUM) through puppeteer-core (report/package.json), and records what a test
// must see empty: console errors, page errors and every request other than the file itself.
import { createRequire } from 'node:module';
import path from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '..', '..', 'report', 'package.json'));
const puppeteer = require('puppeteer-core');

// The flags a closed network needs: no background connections, no component updates.
export async function launchChromium() {
  return puppeteer.launch({
    executablePath: process.env.FLOTILLA_CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--disable-dev-shm-usage'],
  });
}

// A page at `file` (a report.html) with its problems recorded in page.problems.
export async function openReport(browser, file, { width = 1400, height = 1000 } = {}) {
  const page = await browser.newPage();
  await page.setViewport({ width, height });
  const url = pathToFileURL(path.resolve(file)).href;
  page.problems = [];
  await page.setRequestInterception(true);
  page.on('request', (request) => {
    if (request.url() === url) return request.continue();
    // data: URLs are the page's own bytes; anything else would leave the page.
    if (request.url().startsWith('data:')) return request.continue();
    page.problems.push('request: ' + request.url());
    return request.abort();
  });
  page.on('console', (m) => {
    if (m.type() === 'error') page.problems.push('console error: ' + m.text());
  });
  page.on('pageerror', (e) => page.problems.push('page error: ' + e.message));
  page.on('requestfailed', (r) => {
    if (r.url() !== url) page.problems.push('request failed: ' + r.url());
  });
  const started = Date.now();
  await page.goto(url, { waitUntil: 'load', timeout: 60000 });
  await page.waitForFunction(() => window.flotillaReport && window.flotillaReport.ready, { timeout: 60000 });
  // The plots in view draw when the IntersectionObserver reports them: two frames.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  page.openMs = Date.now() - started;
  return page;
}

// How much of a PNG screenshot is not the background: the fraction of pixels that differ from
// the top-left one, and the number of distinct colours (decoded by the browser itself).
export async function screenshotInk(browser, png) {
  const page = await browser.newPage();
  const data = 'data:image/png;base64,' + Buffer.from(png).toString('base64');
  const result = await page.evaluate(async (src) => {
    const img = new Image();
    img.src = src;
    await img.decode();
    const canvas = document.createElement('canvas');
    canvas.width = img.width;
    canvas.height = img.height;
    const g = canvas.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, img.width, img.height).data;
    const colours = new Set();
    let ink = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (d[i] !== d[0] || d[i + 1] !== d[1] || d[i + 2] !== d[2]) ink++;
      if (colours.size < 5000) colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    }
    return { ink: ink / (d.length / 4), colours: colours.size, width: img.width, height: img.height };
  }, data);
  await page.close();
  return result;
}
