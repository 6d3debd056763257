// The page of `flotilla report` (docs/report.md): reads the model that the C++ side
// inlined (#flotilla-model) and draws it with uPlot, offline. window.flotillaReport is the
// page's interface for its tests (tests/report/browser_test.mjs).
(function () {
  'use strict';

  const model = JSON.parse(document.getElementById('flotilla-model').textContent);
  const root = document.getElementById('report');
  const api = { ready: false, model, plots: new Map(), figurePlots: [], drawMs: 0 };
  window.flotillaReport = api;
  const started = performance.now();
  const palette = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2',
    '#7f7f7f', '#bcbd22', '#17becf'];

  // ---- Small helpers -------------------------------------------------------------------

  function el(tag, attrs, ...children) {
    const node = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (k === 'class') node.className = v;
      else if (k.startsWith('on')) node.addEventListener(k.slice(2), v);
      else node.setAttribute(k, v);
    }
    for (const c of children.flat()) {
      if (c === null || c === undefined) continue;
      node.append(c instanceof Node ? c : document.createTextNode(String(c)));
    }
    return node;
  }

  function number(v) {
    if (typeof v !== 'number') return v === null || v === undefined ? '' : String(v);
    if (v === 0 || !isFinite(v)) return String(v);
    const a = Math.abs(v);
    return a >= 1e-3 && a < 1e6 ? String(+v.toPrecision(6)) : v.toExponential(4);
  }

  function text(v) {
    if (Array.isArray(v)) return '[' + v.map(text).join(', ') + ']';
    if (v !== null && typeof v === 'object') return JSON.stringify(v);
    return number(v);
  }

  function table(header, rows) {
    return el('table', {},
      el('thead', {}, el('tr', {}, header.map((h) => el('th', {}, h)))),
      el('tbody', {}, rows.map((r) => el('tr', {}, r.map((c) => el('td', {}, c))))));
  }

  function keyValues(object) {
    return table(['name', 'value'], Object.entries(object || {}).map(([k, v]) => [k, text(v)]));
  }

  function section(title, id, ...body) {
    return el('section', { id }, el('h2', {}, title), ...body);
  }

  // CSV as flotilla writes it: a header, then rows; quoted fields ("...", "" for a quote)
  // only where a field needs them (cases.csv's messages).
  function splitCsvLine(line) {
    if (line.indexOf('"') < 0) return line.split(',');
    const fields = [];
    let field = '';
    let quoted = false;
    for (let i = 0; i < line.length; i++) {
      const c = line[i];
      if (quoted) {
        if (c === '"' && line[i + 1] === '"') { field += '"'; i++; }
        else if (c === '"') quoted = false;
        else field += c;
      } else if (c === '"') quoted = true;
      else if (c === ',') { fields.push(field); field = ''; }
      else field += c;
    }
    fields.push(field);
    return fields;
  }

  // {columns: names, values: [Float64Array per column], strings: [row fields]}.
  function parseCsv(csv, keepStrings) {
    const lines = csv.split('\n').filter((l) => l.length > 0);
    const columns = lines.length ? splitCsvLine(lines[0]) : [];
    const rows = lines.length - 1;
    const values = columns.map(() => new Float64Array(Math.max(rows, 0)));
    const strings = [];
    for (let r = 0; r < rows; r++) {
      const fields = splitCsvLine(lines[r + 1]);
      for (let c = 0; c < columns.length; c++) {
        const f = fields[c];
        values[c][r] = f === undefined || f === '' ? NaN : Number(f);
      }
      if (keepStrings) strings.push(fields);
    }
    return { columns, values, strings, rows };
  }

  // ---- Header and run information -------------------------------------------------------

  const runs = model.runs.map((r, i) => ({ ...r, table: parseCsv(r.csv), color: palette[i % 10] }));
  const compare = model.kind === 'compare';

  function header(ids) {
    const first = runs[0] ? runs[0].run : null;
    const name = first ? first.name : (model.sweep ? model.sweep.summary.sweep : '');
    const status = runs.map((r) => (r.name ? r.name + ': ' : '') + r.run.status +
      (r.partial ? ' (from its .partial files: the run did not complete' +
        (r.superseded ? '; the previous complete run\'s files are still in the folder' : '') +
        ')' : ''));
    return el('header', {},
      el('h1', {}, 'Flotilla ' + model.kind + ': ' + name),
      el('p', { class: 'meta' }, 'Folder ' + model.folder + ' · flotilla ' + model.flotilla +
        (model.variant ? ' · variant ' + model.variant + ' = ' +
          runs.map((r) => r.name).join(', ') : '')),
      status.length ? el('p', { class: 'status' }, status.join(' · ')) : null,
      el('nav', {}, ids.map((id) => el('a', { href: '#' + id }, id))));
  }

  function runSection() {
    const parts = [];
    for (const r of runs) {
      const title = r.name ? ' (' + r.name + ')' : '';
      parts.push(el('details', { open: '' }, el('summary', {}, 'Statistics' + title),
        keyValues(r.run.statistics)));
      parts.push(el('details', {}, el('summary', {}, 'Solver settings' + title),
        keyValues(r.run.solver)));
      parts.push(el('details', {}, el('summary', {}, 'Variants' + title),
        keyValues(r.run.variants)));
      parts.push(el('details', {}, el('summary', {}, 'Parameters, resolved' + title),
        keyValues(r.run.parameters)));
      if (r.run.message) parts.push(el('p', { class: 'error' }, r.run.message));
      if (r.events) {
        const events = parseCsv(r.events, true);
        const shown = events.strings.slice(0, 1000);
        parts.push(el('details', {}, el('summary', {}, 'Events, ' + events.rows +
          ' (zero crossings; events.csv' + (events.rows > shown.length ? ', the first 1000' : '') +
          ')' + title), table(events.columns, shown)));
      }
    }
    if (model.sweep) {
      parts.push(el('details', { open: '' }, el('summary', {}, 'Sweep run'),
        keyValues(model.sweep.run)));
    }
    // Each run's conditions as run.json records them (its parameters), else the diagram's.
    const sources = runs.length ? runs.map((r, i) => ({ name: r.name,
      conditions: r.run.conditions && typeof r.run.conditions === 'object'
        ? Object.entries(r.run.conditions).map(([name, c]) => ({ name, ...c }))
        : (model.diagrams[i] || model.diagrams[0]).conditions }))
      : [{ name: '', conditions: (model.diagrams[0] || {}).conditions || [] }];
    for (const source of sources) {
      if (!source.conditions || !source.conditions.length) continue;
      parts.push(el('h3', {}, 'Conditions' + (source.name ? ' (' + source.name + ')' : '')),
        table(['condition', 'source', 'value', 'must be', 'holds'], source.conditions.map((c) =>
          [c.name, c.source, number(c.value), c.must_be, c.holds ? 'holds' : 'FAILS'])));
    }
    return section('Run', 'run', parts);
  }

  // ---- Plots ---------------------------------------------------------------------------

  let syncingScale = false;
  const timePlots = [];

  // Zooming one time plot zooms them all (linked time axes).
  function linkTime(u) {
    if (syncingScale) return;
    syncingScale = true;
    const { min, max } = u.scales.x;
    for (const other of timePlots) if (other !== u) other.setScale('x', { min, max });
    syncingScale = false;
  }

  function resetAll() {
    for (const u of timePlots) {
      const x = u.data[0];
      if (x.length) u.setScale('x', { min: x[0], max: x[x.length - 1] });
    }
  }

  // Moves every time plot's window by `fraction` of its width (pan), or widens it by
  // `factor` about its middle (zoom out).
  function panBy(fraction) {
    const u = timePlots[0];
    if (!u) return;
    const { min, max } = u.scales.x;
    const d = (max - min) * fraction;
    u.setScale('x', { min: min + d, max: max + d });
  }

  function zoomOut(factor) {
    const u = timePlots[0];
    if (!u) return;
    const { min, max } = u.scales.x;
    const half = (max - min) * factor / 2;
    u.setScale('x', { min: (min + max) / 2 - half, max: (min + max) / 2 + half });
  }
  api.pan = panBy;
  api.zoomOut = zoomOut;
  api.setTime = (min, max) => timePlots[0] && timePlots[0].setScale('x', { min, max });
  api.timeWindows = () => timePlots.map((u) => [u.scales.x.min, u.scales.x.max]);

  function plotWidth(container) {
    return Math.max(320, Math.min(container.clientWidth || 900, 1200) - 20);
  }

  // A time plot of `series` ({label, values, color, dash}) against `time`.
  function timePlot(container, title, time, series) {
    const opts = {
      title, width: plotWidth(container), height: 260,
      scales: { x: { time: false } },
      cursor: { sync: { key: 'flotilla-time' } },
      axes: [{ label: 't [s]' }, {}],
      series: [{ label: 't' }].concat(series.map((s) => ({
        label: s.label, stroke: s.color, width: 1.25, dash: s.dash, value: (u, v) => number(v),
      }))),
      hooks: { setScale: [(u, key) => { if (key === 'x') linkTime(u); }] },
    };
    // A new plot takes the window the others show (and does not push its own on them).
    syncingScale = true;
    const u = new uPlot(opts, [time].concat(series.map((s) => s.values)), container);
    const current = timePlots.find((p) => p.data[0] !== null);
    if (current) u.setScale('x', { min: current.scales.x.min, max: current.scales.x.max });
    syncingScale = false;
    timePlots.push(u);
    return u;
  }

  // A curve through the points in time order (uPlot's own line paths assume x increases),
  // skipping points less than half a pixel from the last one drawn.
  function curvePaths(u, seriesIndex) {
    const [xs, ys] = u.data[seriesIndex];
    const path = new Path2D();
    let lastX = NaN;
    let lastY = NaN;
    let pen = false;
    for (let i = 0; i < xs.length; i++) {
      if (!isFinite(xs[i]) || !isFinite(ys[i])) { pen = false; continue; }
      const px = u.valToPos(xs[i], 'x', true);
      const py = u.valToPos(ys[i], 'y', true);
      if (!pen) { path.moveTo(px, py); pen = true; }
      else if (Math.abs(px - lastX) + Math.abs(py - lastY) >= 0.5 || i === xs.length - 1) path.lineTo(px, py);
      else continue;
      lastX = px;
      lastY = py;
    }
    return { stroke: path, fill: null, clip: null, band: null, gaps: null, flags: 0 };
  }

  function bounds(arrays) {
    let lo = Infinity;
    let hi = -Infinity;
    for (const a of arrays) for (const v of a) if (isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
    return lo <= hi ? [lo, hi] : [0, 1];
  }

  // Ranges around the data, with equal units per pixel on both axes when `equal` (for a
  // plot area of about width x height pixels).
  function xyRanges(series, equal, width, height) {
    let [x0, x1] = bounds(series.map((s) => s.x));
    let [y0, y1] = bounds(series.map((s) => s.y));
    const pad = (a, b) => { const m = (b - a) * 0.05 || 1; return [a - m, b + m]; };
    [x0, x1] = pad(x0, x1);
    [y0, y1] = pad(y0, y1);
    if (equal) {
      const perPixel = Math.max((x1 - x0) / width, (y1 - y0) / height);
      const cx = (x0 + x1) / 2;
      const cy = (y0 + y1) / 2;
      [x0, x1] = [cx - perPixel * width / 2, cx + perPixel * width / 2];
      [y0, y1] = [cy - perPixel * height / 2, cy + perPixel * height / 2];
    }
    return { x: [x0, x1], y: [y0, y1] };
  }

  // An x-y plot (a trajectory): each series its own x and y, in time order (uPlot's mode 2).
  function xyPlot(container, panel, series) {
    const width = plotWidth(container);
    const height = 420;
    // The plot area: the size less the axes (about 70 px), the title and legend (about 110).
    const ranges = xyRanges(series, panel.aspect === 'equal', width - 70, height - 110);
    const opts = {
      mode: 2, title: panel.title, width, height,
      scales: { x: { time: false, range: (u, lo, hi) => (lo === null ? ranges.x : [lo, hi]) },
        y: { range: (u, lo, hi) => (lo === null ? ranges.y : [lo, hi]) } },
      axes: [{ label: panel.xlabel || '' }, { label: panel.ylabel || '' }],
      legend: { live: false },
      series: [{}].concat(series.map((s) => ({
        label: s.label, stroke: s.color, width: s.width || 1.25, dash: s.dash,
        paths: curvePaths, points: { show: false },
      }))),
    };
    const u = new uPlot(opts, [null].concat(series.map((s) => [s.x, s.y])), container);
    u.setScale('x', { min: ranges.x[0], max: ranges.x[1] });
    u.setScale('y', { min: ranges.y[0], max: ranges.y[1] });
    return u;
  }

  // ---- Signals: one card per logged port, plotted when it comes into view ---------------

  const diagram = model.diagrams[0] || { blocks: [], log: [], figures: {} };

  // Groups of columns: the columns one block output port gives, in log order.
  function signalGroups() {
    const columns = runs.length ? runs[0].table.columns.slice(1) : [];
    const portOf = new Map((diagram.columns || []).map((c) => [c.column, c.port]));
    const groups = new Map();
    for (const c of columns) {
      const port = portOf.get(c) || c;
      if (!groups.has(port)) groups.set(port, []);
      groups.get(port).push(c);
    }
    return [...groups.entries()].map(([port, cols]) => ({ port, columns: cols }));
  }

  function sameArray(a, b) {
    if (a.length !== b.length) return false;
    for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
    return true;
  }

  // Series of different runs on one time axis: the union of their times (uPlot.join), each
  // series null where its run has no row. `parts`: [{time, values: [arrays]}].
  function alignTimes(parts) {
    if (parts.every((p) => sameArray(p.time, parts[0].time))) {
      return [parts[0].time].concat(parts.flatMap((p) => p.values));
    }
    return uPlot.join(parts.map((p) => [p.time].concat(p.values)));
  }

  const cards = new Map();  // column -> card

  function drawCard(card) {
    if (card.plot) return card.plot;
    const series = [];
    const parts = [];
    card.columnOfSeries = [];
    runs.forEach((r, ri) => {
      const values = [];
      card.group.columns.forEach((column, k) => {
        const index = r.table.columns.indexOf(column);
        if (index < 0) return;
        values.push(r.table.values[index]);
        card.columnOfSeries.push(column);
        series.push({
          label: compare ? column + ' (' + r.name + ')' : column,
          color: compare ? palette[(k * runs.length + ri) % 10] : palette[k % 10],
          dash: compare && ri > 0 ? [6, 3] : undefined,
        });
      });
      if (values.length) parts.push({ time: r.table.values[0], values });
    });
    const data = alignTimes(parts);
    card.plot = timePlot(card.body, card.group.port, data[0],
      series.map((s, i) => ({ ...s, values: data[i + 1] })));
    for (const c of card.group.columns) api.plots.set(c, card.plot);
    return card.plot;
  }

  function signalsSection() {
    if (!runs.length) return null;
    const groups = signalGroups();
    const list = el('div', { class: 'signal-list' });
    const plots = el('div', { class: 'plots' });
    const observer = 'IntersectionObserver' in window ? new IntersectionObserver((entries) => {
      for (const e of entries) if (e.isIntersecting) drawCard(e.target.flotillaCard);
    }, { rootMargin: '600px' }) : null;
    for (const g of groups) {
      const body = el('div', { class: 'plot-body' });
      const node = el('div', { class: 'card', 'data-port': g.port }, body);
      const card = { group: g, body, node, plot: null };
      node.flotillaCard = card;
      for (const c of g.columns) cards.set(c, card);
      plots.append(node);
      list.append(el('button', {
        class: 'signal', title: g.columns.join(', '),
        onclick: () => showSignal(g.columns[0]),
      }, g.port + (g.columns.length > 1 ? ' [' + g.columns.length + ']' : '')));
      if (observer) observer.observe(node);
    }
    return section('Signals', 'signals',
      el('p', {}, 'Drag to zoom (all time axes follow); ',
        el('button', { onclick: () => panBy(-0.5) }, '\u25c0 pan'),
        el('button', { onclick: () => panBy(0.5) }, 'pan \u25b6'),
        el('button', { onclick: () => zoomOut(2) }, 'zoom out'), ' ',
        el('button', { onclick: resetAll }, 'reset'),
        ' (or double-click) to see it all; click a legend entry to ' +
        'hide or show its series. ' + (compare ? 'Runs overlaid: ' +
          runs.map((r, i) => r.name + (i ? ' (dashed)' : ' (solid)')).join(', ') + '.' : '')),
      el('div', { class: 'signals' }, list, plots));
  }

  // Plots the card of `column` (drawing it if needed), scrolls to it and returns what it shows.
  function showSignal(column) {
    const card = cards.get(column);
    if (!card) return null;
    const plot = drawCard(card);
    card.node.scrollIntoView({ block: 'center' });
    card.node.classList.add('flash');
    setTimeout(() => card.node.classList.remove('flash'), 900);
    const shown = [];
    card.columnOfSeries.forEach((c, i) => {
      if (c !== column) return;
      const values = plot.data[i + 1];
      let points = 0;
      for (const v of values) if (v !== null && v !== undefined) points++;
      shown.push({ label: plot.series[i + 1].label, points });
    });
    return { column, series: shown.length, points: plot.data[0].length,
      runs: shown.map((s) => s.label), pointsPerSeries: shown.map((s) => s.points) };
  }
  api.showSignal = showSignal;
  api.columns = () => (runs.length ? runs[0].table.columns.slice(1) : []);

  // ---- The diagram ----------------------------------------------------------------------

  function blockPanel(block) {
    const params = block.params === null ? [['(not readable)', '']]
      : Object.entries(block.params).map(([k, v]) => [k, text(v)]);
    return el('div', { class: 'block-panel' },
      el('h3', {}, block.name), el('p', {}, block.type + ' · ' + block.origin +
        (block.continuous_states ? ' · ' + block.continuous_states + ' continuous states' : '') +
        (block.discrete ? ' · discrete' : '')),
      el('h4', {}, 'Parameters (as written)'), table(['name', 'value'], params),
      el('h4', {}, 'Ports'), table(['port', 'width', 'from'],
        block.inputs.map((p) => ['in ' + p.name, p.width, p.source])
          .concat(block.outputs.map((p) => ['out ' + p.name, p.width, '']))),
      el('h4', {}, 'Logged signals'),
      block.logged.length ? el('div', {}, block.logged.map((c) => el('button', {
        class: 'signal', onclick: () => showSignal(c),
      }, c))) : el('p', {}, 'none'));
  }

  function drawing(d, info) {
    const holder = el('div', { class: 'svg-holder' });
    if (d.svg === null) {
      holder.append(el('p', {}, 'Not drawn: ' + d.not_drawn));
      holder.append(table(['block', 'type'], d.blocks.map((b) => [b.name, b.type])));
      return holder;
    }
    holder.innerHTML = d.svg;
    // Fit to the width (the viewBox keeps the proportions); a click on the frame toggles 100 %.
    const svg = holder.querySelector('svg');
    const natural = [svg.getAttribute('width'), svg.getAttribute('height')];
    const fit = () => { svg.setAttribute('width', '100%'); svg.removeAttribute('height'); };
    fit();
    holder.flotillaZoom = () => {
      if (svg.getAttribute('width') === '100%') {
        svg.setAttribute('width', natural[0]);
        svg.setAttribute('height', natural[1]);
      } else fit();
    };
    const byName = new Map(d.blocks.map((b) => [b.name, b]));
    for (const node of holder.querySelectorAll('g.node')) {
      const block = byName.get(node.querySelector('title').textContent);
      if (!block) continue;
      node.classList.add('block');
      const show = () => { info.replaceChildren(blockPanel(block)); };
      node.addEventListener('mouseenter', show);
      node.addEventListener('click', show);
    }
    // A cluster's label collapses or expands its blocks.
    for (const cluster of holder.querySelectorAll('g.cluster')) {
      const label = cluster.querySelector('text');
      if (!label) continue;
      label.classList.add('cluster-label');
      label.addEventListener('click', () => collapse(holder, cluster, d));
    }
    return holder;
  }

  // Hides the blocks inside the cluster (and the edges between them), or shows them again.
  function collapse(holder, cluster, d) {
    const prefix = cluster.querySelector('text').textContent + '/';
    const collapsed = !cluster.classList.contains('collapsed');
    cluster.classList.toggle('collapsed', collapsed);
    const inside = (name) => name.startsWith(prefix);
    for (const node of holder.querySelectorAll('g.node')) {
      if (inside(node.querySelector('title').textContent)) node.style.display = collapsed ? 'none' : '';
    }
    for (const edge of holder.querySelectorAll('g.edge')) {
      const [from, to] = edge.querySelector('title').textContent.split('->');
      if (inside(from) && inside(to)) edge.style.display = collapsed ? 'none' : '';
    }
    void d;
  }

  function diagramSection() {
    const info = el('div', { class: 'info' }, el('p', {},
      'Hover over or click a block for its parameters, ports and logged signals; click a ' +
      'subsystem\'s label to collapse it.'));
    const views = model.diagrams.map((d) => drawing(d, info));
    const choose = model.diagrams.length > 1 ? el('span', {}, 'Diagram of ',
      model.diagrams.map((d, i) => el('button', {
        onclick: () => views.forEach((v, j) => { v.style.display = i === j ? '' : 'none'; }),
      }, d.choice))) : null;
    views.forEach((v, j) => { v.style.display = j === 0 ? '' : 'none'; });
    const d = model.diagrams[0];
    return section('Diagram', 'diagram',
      el('p', {}, d.file + ': ' + d.blocks.length + ' blocks' +
        (d.description ? '. ' + d.description : '')),
      el('p', {}, choose, el('button', {
        onclick: () => views.forEach((v) => v.flotillaZoom && v.flotillaZoom()),
      }, 'fit / actual size')),
      el('div', { class: 'diagram' }, el('div', { class: 'views' }, views), info));
  }

  // ---- The diagram's figures, live ------------------------------------------------------

  function runByChoice(choice) {
    if (!choice) return runs[0];
    return runs.find((r) => r.name === choice) ||
      runs.find((r) => Object.values(r.run.variants || {}).includes(choice) && !compare);
  }

  function figuresSection() {
    if (!runs.length) return null;
    const lists = diagram.figures || {};
    const wanted = compare ? (lists[model.variant] || []) : Object.values(lists).flat();
    const body = [];
    for (const fig of wanted) {
      const figure = el('div', { class: 'figure' }, el('h3', {}, fig.title || fig.name));
      for (const panel of fig.panels || []) {
        const series = [];
        (panel.series || []).forEach((s, k) => {
          const r = runByChoice(s.choice);
          if (!r) return;
          const xi = r.table.columns.indexOf(s.x);
          const yi = r.table.columns.indexOf(s.y);
          if (xi < 0 || yi < 0) return;
          series.push({ label: s.title || s.y, x: r.table.values[xi], y: r.table.values[yi],
            color: palette[k % 10], width: s.width, dash: s.style === 'dashed' ? [6, 3] : undefined });
        });
        if (!series.length) continue;
        const holder = el('div', { class: 'card' });
        figure.append(holder);
        const isTime = (panel.series || []).every((s) => s.x === 'time');
        body.push(() => {
          if (!isTime) {
            api.figurePlots.push(xyPlot(holder, panel, series));
            return;
          }
          const data = alignTimes(series.map((s) => ({ time: s.x, values: [s.y] })));
          api.figurePlots.push(timePlot(holder, panel.title, data[0],
            series.map((s, i) => ({ ...s, values: data[i + 1] }))));
        });
      }
      if (figure.childElementCount > 1) body.push(figure);
    }
    if (!body.length) return null;
    const nodes = body.filter((b) => b instanceof Node);
    const draws = body.filter((b) => typeof b === 'function');
    const s = section('Figures', 'figures', el('p', {}, 'The diagram\'s figures, live.'), nodes);
    s.flotillaDraw = () => draws.forEach((f) => f());
    return s;
  }

  // ---- Metrics: a run's, or a comparison's side by side ---------------------------------

  function metricRows(metrics, names) {
    const rows = [];
    const keys = Object.keys(metrics[0] || {});
    for (const k of keys) {
      const values = metrics.map((m) => m[k]);
      if (Array.isArray(values[0])) {
        values[0].forEach((_, i) => rows.push([k + '[' + (i + 1) + ']']
          .concat(values.map((v) => (Array.isArray(v) ? text(v[i]) : ''))).concat(
            names.length === 2 ? [ratio(values[1], values[0], i)] : [])));
      } else {
        rows.push([k].concat(values.map(text)).concat(names.length === 2
          ? [ratio(values[1], values[0])] : []));
      }
    }
    return rows;
  }

  function ratio(b, a, i) {
    const x = i === undefined ? a : (Array.isArray(a) ? a[i] : NaN);
    const y = i === undefined ? b : (Array.isArray(b) ? b[i] : NaN);
    return typeof x === 'number' && typeof y === 'number' && x !== 0 ? number(y / x) : '';
  }

  function metricsSection() {
    if (compare) {
      const names = Object.keys(model.comparison);
      const metrics = names.map((n) => model.comparison[n]);
      return section('Metrics', 'metrics', table(['metric'].concat(names).concat(
        names.length === 2 ? [names[1] + ' / ' + names[0]] : []), metricRows(metrics, names)));
    }
    if (runs.length && runs[0].metrics) {
      return section('Metrics', 'metrics', table(['metric', 'value'],
        metricRows([runs[0].metrics], ['value'])));
    }
    return null;
  }

  // ---- Sweeps: the summary, and each metric against each swept number --------------------

  function sweepSection() {
    if (!model.sweep) return null;
    const summary = model.sweep.summary;
    const groups = summary.groups || [];
    const metrics = [...new Set(groups.flatMap((g) => Object.keys(g.metrics || {})))];
    const parts = [el('p', {}, summary.description || ''), table(['group', 'cases', 'failed']
      .concat(metrics.map((m) => m + ' (mean ± std)')), groups.map((g) => [g.group, g.cases,
      g.failed].concat(metrics.map((m) => (g.metrics[m]
      ? number(g.metrics[m].mean) + ' ± ' + number(g.metrics[m].std) : '')))))];
    const spread = summary.seeds > 1 ? 'min to max over ' + summary.seeds + ' seeds'
      : 'min to max over each group\'s cases';
    // A numeric setting is an axis; the other settings make the series.
    const settingNames = Object.keys((groups[0] || {}).settings || {});
    const axis = settingNames.find((s) => groups.every((g) => typeof g.settings[s] === 'number'));
    const draws = [];
    if (axis) {
      const others = settingNames.filter((s) => s !== axis);
      const seriesKey = (g) => others.map((o) => o + '=' + g.settings[o]).join(' ') || 'all';
      const keys = [...new Set(groups.map(seriesKey))];
      const xs = [...new Set(groups.map((g) => g.settings[axis]))].sort((a, b) => a - b);
      for (const m of metrics) {
        const holder = el('div', { class: 'card' });
        parts.push(holder);
        const series = [];
        const bands = [];
        keys.forEach((key, k) => {
          const at = (x, stat) => {
            const g = groups.find((h) => seriesKey(h) === key && h.settings[axis] === x);
            return g && g.metrics[m] ? g.metrics[m][stat] : null;
          };
          const color = palette[k % 10];
          const base = series.length + 1;
          series.push({ label: key + ' mean', stroke: color, values: xs.map((x) => at(x, 'mean')) });
          series.push({ label: key + ' min', stroke: color, dash: [2, 3], values: xs.map((x) => at(x, 'min')) });
          series.push({ label: key + ' max', stroke: color, dash: [2, 3], values: xs.map((x) => at(x, 'max')) });
          bands.push({ series: [base + 2, base + 1], fill: color + '22' });
        });
        const log = xs.every((x) => x > 0) && xs[xs.length - 1] / xs[0] >= 100;
        draws.push(() => new uPlot({
          title: m + ' against ' + axis + ' (mean; ' + spread + ')',
          width: plotWidth(holder), height: 260, bands,
          scales: { x: { time: false, distr: log ? 3 : 1 } },
          axes: [{ label: axis }, {}],
          series: [{ label: axis }].concat(series.map((s) => ({
            label: s.label, stroke: s.stroke, dash: s.dash, width: 1.5, points: { show: true },
            value: (u, v) => number(v),
          }))),
        }, [xs].concat(series.map((s) => s.values)), holder));
      }
    }
    const cases = parseCsv(model.sweep.cases, true);
    parts.push(el('details', {}, el('summary', {}, 'Every case (cases.csv)'),
      table(cases.columns, cases.strings)));
    const s = section('Sweep', 'sweep', parts);
    s.flotillaDraw = () => draws.forEach((f) => f());
    return s;
  }

  // ---- The page -------------------------------------------------------------------------

  const sections = [diagramSection(), signalsSection(), figuresSection(), metricsSection(),
    sweepSection(), runSection()].filter((s) => s !== null);
  root.append(header(sections.map((s) => s.id)), ...sections);
  for (const s of sections) if (s.flotillaDraw) s.flotillaDraw();
  api.drawMs = performance.now() - started;
  api.ready = true;
  document.body.setAttribute('data-ready', 'true');
})();
