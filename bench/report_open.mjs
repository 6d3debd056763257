// How long a report takes to open and draw in headless Chromium (docs/report.md):
//   node bench/report_open.mjs DIR/report.html [repeats]
// prints, per opening, the time from navigation until the page is ready and the plots in
// view are drawn, and the page's own time (parsing the data, building the sections).
// A figure to read, not a test: this machine is shared.
import { launchChromium, openReport } from '../tests/report/browser.mjs';

const file = process.argv[2];
const repeats = Number(process.argv[3] || 5);
if (!file) {
  console.error('usage: node bench/report_open.mjs DIR/report.html [repeats]');
  process.exit(2);
}
const browser = await launchChromium();
const open = [];
const own = [];
for (let i = 0; i < repeats; i++) {
  const page = await openReport(browser, file);
  open.push(page.openMs);
  own.push(await page.evaluate(() => window.flotillaReport.drawMs));
  if (page.problems.length) console.log('problems:', page.problems);
  await page.close();
}
await browser.close();
const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
console.log(`report ${file}: opened and drawn in ${median(open)} ms (median of ${repeats}; ` +
  `all: ${open.join(', ')}); the page's own work ${median(own).toFixed(0)} ms`);
