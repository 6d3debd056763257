// flotilla report in a real browser: headless Chromium opens report.html from a file URL.
//   node tests/report/browser_test.mjs FLOTILLA_EXECUTABLE
// run from the repository's root (ctest does). For a run, a compare and a sweep report it
// checks that the SVG has one node per block (the count `flotilla check` prints), that every
// logged column can be plotted with all its rows (counted in signals.csv), that a compare
// overlays both choices, that the sweep's metrics are plotted, that clicking a block shows
// it, that the page makes no request and logs no error, and that a screenshot is not blank.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launchChromium, openReport, screenshotInk } from './browser.mjs';

const flotilla = path.resolve(process.argv[2] || 'build/flotilla');
const work = fs.mkdtempSync(path.join(os.tmpdir(), 'flotilla-report-'));
const msd = 'diagrams/examples/mass_spring_damper.json';

function run(args) {
  return execFileSync(flotilla, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

function blockCount(diagram, extra = []) {
  const m = /(\d+) blocks,/.exec(run(['check', diagram, ...extra]));
  assert.ok(m, 'flotilla check prints the block count');
  return Number(m[1]);
}

function csvShape(file) {
  const lines = fs.readFileSync(file, 'utf8').split('\n').filter((l) => l.length > 0);
  return { columns: lines[0].split(',').slice(1), rows: lines.length - 1 };
}

const results = [];
function check(name, fn) {
  results.push({ name, fn });
}

// What every report must do: nodes, signals, no problems, ink on the screen.
async function common(browser, page, { blocks, choices, dir }) {
  const nodes = await page.$$eval('#diagram .svg-holder:first-child svg g.node', (n) => n.length);
  assert.equal(nodes, blocks, 'one SVG node per block');
  const titles = await page.$$eval('#diagram .svg-holder:first-child svg g.node title', (t) => t.map((x) => x.textContent));
  const names = await page.evaluate(() => window.flotillaReport.model.diagrams[0].blocks.map((b) => b.name));
  assert.deepEqual([...titles].sort(), [...names].sort(), 'the nodes are the blocks');
  if (choices.length) {
    const shapes = choices.map((c) => csvShape(path.join(dir, c, 'signals.csv')));
    const shape = shapes[0];
    const columns = await page.evaluate(() => window.flotillaReport.columns());
    assert.deepEqual(columns, shape.columns, 'every logged column is offered');
    for (const column of shape.columns) {
      const shown = await page.evaluate((c) => window.flotillaReport.showSignal(c), column);
      assert.equal(shown.series, choices.length, column + ': one series per run');
      // Each run's series has every row of its own signals.csv, on the union of the times.
      choices.forEach((choice, i) => {
        assert.equal(shown.pointsPerSeries[i], shapes[i].rows, column + ' (' + choice + '): every row plotted');
        if (choice) assert.ok(shown.runs[i].endsWith('(' + choice + ')'), column + ': ' + choice + ' overlaid');
      });
      assert.ok(shown.points >= Math.max(...shapes.map((x) => x.rows)), column + ': the times of every run');
    }
    // A plot's canvas has drawn lines: some pixels are not transparent.
    const inked = await page.evaluate(() => {
      const canvas = document.querySelector('#signals canvas');
      const g = canvas.getContext('2d');
      const d = g.getImageData(0, 0, canvas.width, canvas.height).data;
      let n = 0;
      for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n++;
      return n;
    });
    assert.ok(inked > 500, 'the first plot drew lines (' + inked + ' pixels)');
  }
  // Clicking a block shows its panel.
  const first = names[0];
  await page.evaluate((name) => {
    for (const n of document.querySelectorAll('#diagram svg g.node')) {
      if (n.querySelector('title').textContent === name) n.dispatchEvent(new MouseEvent('click'));
    }
  }, first);
  const panel = await page.$eval('.block-panel h3', (h) => h.textContent);
  assert.equal(panel, first, 'clicking a block shows its parameters');
  await page.evaluate(() => window.scrollTo(0, 0));
  // A block's logged signal, clicked in its panel, is plotted and its plot scrolled to.
  const withLog = await page.evaluate(() => window.flotillaReport.model.diagrams[0].blocks
    .filter((b) => b.logged.length).map((b) => [b.name, b.logged[0]]).pop());
  if (withLog && choices.length) {
    await page.evaluate((name) => {
      for (const n of document.querySelectorAll('#diagram svg g.node')) {
        if (n.querySelector('title').textContent === name) n.dispatchEvent(new MouseEvent('click'));
      }
    }, withLog[0]);
    await page.evaluate(() => document.querySelector('.block-panel button.signal').click());
    assert.ok(await page.evaluate((c) => window.flotillaReport.plots.has(c), withLog[1]),
      withLog[1] + ' plotted from ' + withLog[0] + "'s panel");
    assert.ok(await page.$('.card.flash'), 'and its plot shown');
  }
  await page.evaluate(() => window.scrollTo(0, 0));
  const png = await page.screenshot({ fullPage: false });
  fs.writeFileSync(path.join(dir, 'screenshot.png'), png);
  const ink = await screenshotInk(browser, png);
  assert.ok(ink.ink > 0.02 && ink.colours > 20, 'the screenshot is not blank: ' + JSON.stringify(ink));
  assert.deepEqual(page.problems, [], 'no request, console error or page error');
}

check('a run: diagram with a subsystem, every signal', async (browser) => {
  const dir = path.join(work, 'run');
  run(['run', msd, '--out', dir, '--report']);
  const page = await openReport(browser, path.join(dir, 'report.html'));
  await common(browser, page, { blocks: blockCount(msd), choices: [''], dir });
  // The subsystem is a cluster; clicking its label hides its blocks, again shows them.
  const hidden = async () => page.$$eval('#diagram svg g.node', (n) => n.filter((x) => x.style.display === 'none').length);
  await page.evaluate(() => document.querySelector('#diagram svg g.cluster text').dispatchEvent(new MouseEvent('click')));
  assert.equal(await hidden(), 2, 'the plant cluster collapses its two blocks');
  await page.evaluate(() => document.querySelector('#diagram svg g.cluster text').dispatchEvent(new MouseEvent('click')));
  assert.equal(await hidden(), 0, 'and expands them again');
  // The run's facts: the statistics and the metrics of the run.
  const runJson = JSON.parse(fs.readFileSync(path.join(dir, 'run.json'), 'utf8'));
  const statistics = await page.$eval('#run table', (t) => t.textContent);
  assert.ok(statistics.includes('steps' + runJson.statistics.steps), 'the steps are shown');
  const metrics = JSON.parse(fs.readFileSync(path.join(dir, 'metrics.json'), 'utf8'));
  const metricText = await page.$eval('#metrics table', (t) => t.textContent);
  assert.ok(metricText.includes('x_peak'), 'the metrics are shown: ' + Object.keys(metrics));
  // The diagram's figure is live.
  assert.ok(await page.evaluate(() => window.flotillaReport.figurePlots.length) >= 1, 'figures plotted');
});

check('a compare: both choices overlaid, metrics side by side with the ratio', async (browser) => {
  const dir = path.join(work, 'compare');
  run(['compare', msd, '--variant', 'force=step,sine', '--no-figures', '--out', dir]);
  // The sine run ends early (as a run that a Stop block ends would): its rows are its own.
  const sine = path.join(dir, 'sine', 'signals.csv');
  const lines = fs.readFileSync(sine, 'utf8').split('\n');
  fs.writeFileSync(sine, lines.slice(0, 700).join('\n') + '\n');
  run(['report', dir]);
  const page = await openReport(browser, path.join(dir, 'report.html'));
  await common(browser, page, { blocks: blockCount(msd), choices: ['step', 'sine'], dir });
  const comparison = JSON.parse(fs.readFileSync(path.join(dir, 'comparison.json'), 'utf8'));
  const header = await page.$$eval('#metrics th', (h) => h.map((x) => x.textContent));
  assert.deepEqual(header, ['metric', 'step', 'sine', 'sine / step']);
  const row = await page.$$eval('#metrics tbody tr', (rows) => rows.map((r) => [...r.children].map((c) => c.textContent)));
  const peak = row.find((r) => r[0] === 'x_peak');
  const expected = comparison.sine.x_peak / comparison.step.x_peak;
  assert.ok(Math.abs(Number(peak[3]) - expected) <= 1e-5 * Math.abs(expected), 'the ratio ' + peak[3] + ' against ' + expected);
  // Linked time axes: zooming one plot zooms every time plot; pan moves them all.
  await page.evaluate(() => window.flotillaReport.setTime(2, 6));
  let windows = await page.evaluate(() => window.flotillaReport.timeWindows());
  assert.ok(windows.length >= 3, 'several time plots drawn');
  for (const w of windows) assert.deepEqual(w, [2, 6], 'every time axis follows the zoom');
  await page.evaluate(() => window.flotillaReport.pan(0.5));
  windows = await page.evaluate(() => window.flotillaReport.timeWindows());
  for (const w of windows) assert.deepEqual(w, [4, 8], 'every time axis follows the pan');
  await page.evaluate(() => window.flotillaReport.zoomOut(2));
  windows = await page.evaluate(() => window.flotillaReport.timeWindows());
  for (const w of windows) assert.deepEqual(w, [2, 10], 'and zooming out');
  // reset: every plot's whole run again.
  await page.evaluate(() => [...document.querySelectorAll('#signals button')].find((b) => b.textContent === 'reset').click());
  windows = await page.evaluate(() => window.flotillaReport.timeWindows());
  for (const w of windows) assert.deepEqual(w, [0, 20], 'reset shows the whole run');
  // A legend entry hides its series, a second click shows it again.
  const shown = () => page.evaluate(() => window.flotillaReport.plots.get('x').series[1].show);
  await page.evaluate(() => document.querySelector('#signals .u-legend .u-series:nth-child(2) th').click());
  assert.equal(await shown(), false, 'a legend click hides the series');
  await page.evaluate(() => document.querySelector('#signals .u-legend .u-series:nth-child(2) th').click());
  assert.equal(await shown(), true, 'and shows it again');
  // The figures section overlays the choices as the diagram's figures say.
  assert.ok(await page.evaluate(() => window.flotillaReport.figurePlots.length) >= 1, 'figures plotted');
});

check('a sweep: the summary and each metric against the swept parameter', async (browser) => {
  const dir = path.join(work, 'sweep');
  const sweepFile = path.join(work, 'damping.json');
  fs.writeFileSync(sweepFile, JSON.stringify({
    diagram: path.resolve(msd), variants: { force: ['step', 'sine'] },
    parameters: { c: [0.2, 0.4, 0.8] }, solver: { t_final: 5 }, metrics: ['x_peak', 'x_final'],
  }));
  run(['sweep', sweepFile, '--quiet', '--out', dir, '--report']);
  const page = await openReport(browser, path.join(dir, 'report.html'));
  await common(browser, page, { blocks: blockCount(msd), choices: [], dir });
  const plots = await page.$$eval('#sweep .uplot', (p) => p.length);
  assert.equal(plots, 2, 'one plot per metric');
  const legend = await page.$$eval('#sweep .uplot', (p) => p[0].textContent);
  assert.ok(legend.includes('force=step') && legend.includes('force=sine'), 'a series per force');
  const cases = await page.$$eval('#sweep details tbody tr', (r) => r.length);
  assert.equal(cases, 6, 'every case listed');
});

check('a run with zero crossings: its events listed', async (browser) => {
  const dir = path.join(work, 'events');
  const diagram = 'diagrams/examples/bouncing_ball.json';
  run(['run', diagram, '--out', dir, '--report']);
  const page = await openReport(browser, path.join(dir, 'report.html'));
  await common(browser, page, { blocks: blockCount(diagram), choices: [''], dir });
  const events = fs.readFileSync(path.join(dir, 'events.csv'), 'utf8').split('\n').filter((l) => l).length - 1;
  assert.ok(events > 3, 'the ball bounces (' + events + ' events)');
  const listed = await page.$$eval('#run details', (d) => {
    const e = d.find((x) => x.querySelector('summary').textContent.startsWith('Events'));
    return e ? e.querySelectorAll('tbody tr').length : -1;
  });
  assert.equal(listed, Math.min(events, 1000), 'every event listed');
});

check('a compare without metrics: every choice folder reported', async (browser) => {
  const dir = path.join(work, 'no_metrics');
  const diagram = 'diagrams/examples/saturated_pi.json';
  run(['compare', diagram, '--variant', 'anti_windup=on,off', '--no-figures', '--out', dir, '--report']);
  const page = await openReport(browser, path.join(dir, 'report.html'));
  await common(browser, page, { blocks: blockCount(diagram), choices: ['off', 'on'], dir });
});

check('the formation: clusters per vessel, every one of its blocks drawn', async (browser) => {
  const dir = path.join(work, 'formation');
  run(['run', 'diagrams/paper/formation.json', '--t-final', '1', '--out', dir]);
  run(['report', dir]);
  const page = await openReport(browser, path.join(dir, 'report.html'));
  // A zoom holds for the plots drawn later (as they come into view, or are asked for).
  await page.evaluate(() => window.flotillaReport.setTime(0.2, 0.6));
  const last = await page.evaluate(() => window.flotillaReport.columns().pop());
  await page.evaluate((c) => window.flotillaReport.showSignal(c), last);
  await page.evaluate(() => new Promise((r) => setTimeout(r, 300)));
  const windows = await page.evaluate(() => window.flotillaReport.timeWindows());
  assert.ok(windows.length > 3, 'plots drawn');
  for (const w of windows) assert.deepEqual(w, [0.2, 0.6], 'a later plot keeps the zoom');
  await common(browser, page, { blocks: blockCount('diagrams/paper/formation.json'), choices: [''], dir });
  const clusters = await page.$$eval('#diagram svg g.cluster', (c) => c.length);
  assert.ok(clusters >= 5, 'a cluster per vessel (' + clusters + ')');
});

const browser = await launchChromium();
let failed = 0;
try {
  for (const { name, fn } of results) {
    try {
      await fn(browser);
      console.log('ok   ' + name);
    } catch (e) {
      failed++;
      console.log('FAIL ' + name + '\n     ' + (e.stack || e));
    }
  }
} finally {
  await browser.close();
}
if (failed === 0) fs.rmSync(work, { recursive: true, force: true });
else console.log('kept ' + work);
process.exit(failed === 0 ? 0 : 1);
