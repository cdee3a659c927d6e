// A sweep's page (tools/report/report.h): the best configurations, the one- and two-key plots,
// the aggregate per configuration in a sortable table with each configuration's rows, and the
// saved runs. Data: D (SweepPageData).
'use strict';

const R = D.result;
const META = D.meta;
const KEYS = META.param_keys || [];
const OBJECTIVE = R.objective;
const HIGHER = D.objectives[OBJECTIVE] !== false;

function columnRows(cols) {
  const n = cols.data.length ? cols.data[0].length : 0;
  const rows = [];
  for (let i = 0; i < n; i++) {
    const r = {};
    cols.columns.forEach((c, j) => (r[c] = cols.data[j][i]));
    rows.push(r);
  }
  return rows;
}

const AGG = columnRows(D.aggregate);
const BY_CONFIG = new Map(AGG.map((r) => [r.config, r]));
const RANK = new Map(D.rank.map((c, i) => [c, i + 1]));
for (const r of AGG) r.rank = RANK.get(r.config);
const SAVED = new Map();
for (const s of D.saved_runs) {
  if (!SAVED.has(s.config)) SAVED.set(s.config, []);
  SAVED.get(s.config).push(s);
}
// The aggregates the registry gives a heading, in its order, that aggregate.csv has.
const METRICS = REGISTRY.aggregate.filter((m) => m.column && D.aggregate.columns.includes(m.name)).map((m) => [m.name, m.column]);
if (D.aggregate.columns.includes('match_chi2')) METRICS.push(['match_chi2', 'match \u03c7\u00b2']);
const LABEL = Object.fromEntries(METRICS);
const higherIsBetter = (m) => D.objectives[m] !== false;
const configText = (r) => KEYS.map((k) => k + '=' + r[k]).join(', ');
// A swept key's column: its last part as the heading, the whole key as its tooltip.
const keyColumn = (k, sample) => ({key: k, label: k.split('.').pop(), title: k, num: typeof sample === 'number'});

function verdict() {
  const best = BY_CONFIG.get(R.best_config);
  return h('div', {class: 'verdict neutral', role: 'status', id: 'verdict'},
    h('span', {class: 'badge', id: 'verdict-text'}, 'BEST: config ' + R.best_config),
    h('ul', {}, h('li', {}, best ? configText(best) || '(no key swept but the population)' : DASH),
      h('li', {}, OBJECTIVE + ' ' + fmt(best ? best[OBJECTIVE] : null, digitsFor(OBJECTIVE)) + ' (' + (HIGHER ? 'higher' : 'lower') + ' is better)' +
        (OBJECTIVE === 'success_rate' ? '' : ', success rate ' + fmt(best ? best.success_rate : null, 3)) + ', mean error ' + fmt(best ? best.target_error_mean_mm : null, 2) + ' mm, false positives per scan ' +
        fmt(best ? best.false_positives_per_scan : null, 3))));
}

function savedLinks(config) {
  const runs = SAVED.get(config) || [];
  if (!runs.length) return h('span', {class: 'muted'}, DASH);
  return h('span', {}, runs.map((s, i) => [i ? ', ' : '', s.page ? h('a', {href: encodeURI(s.page), class: 'saved-run-link'}, s.member) : s.member]));
}

function bestSection() {
  const top = D.rank.slice(0, 5).map((c) => BY_CONFIG.get(c));
  const columns = [
    {key: 'rank', label: 'rank', num: true},
    {key: 'config', label: 'config', num: true},
    ...KEYS.map((k) => keyColumn(k, top[0][k])),
    ...METRICS.map(([k, l]) => ({key: k, label: l, num: true, digits: digitsFor(k)})),
    {key: 'saved', label: 'saved runs', cell: (r) => savedLinks(r.config), value: (r) => (SAVED.get(r.config) || []).length},
  ];
  return section('best', 'Best configurations', sortableTable(columns, top, {id: 'best-table'}),
    h('p', {class: 'note'}, 'By ' + OBJECTIVE + ' (' + (HIGHER ? 'higher' : 'lower') + ' is better); ties by success rate, then fewer false positives, then lower mean error (docs/sweeps.md).'));
}

// --- Plots ------------------------------------------------------------------------------------

// The distinct values of key k, sorted numerically when all are numbers.
function valuesOf(k) {
  const seen = [];
  for (const r of AGG) if (!seen.includes(r[k])) seen.push(r[k]);
  if (seen.every((v) => typeof v === 'number')) seen.sort((a, b) => a - b);
  return seen;
}
const mean = (xs) => { const v = xs.filter((x) => typeof x === 'number'); return v.length ? v.reduce((a, b) => a + b, 0) / v.length : null; };

function plotsSection() {
  if (!KEYS.length) return section('plots', 'Plots', h('p', {}, 'Only the population (seed) was swept: one configuration, no key to plot.'));
  const xSel = h('select', {id: 'plot-x'}, KEYS.map((k, i) => h('option', {value: k, selected: i === 0}, k)));
  const ySel = h('select', {id: 'plot-y'}, h('option', {value: ''}, '(none: lines)'), KEYS.map((k, i) => h('option', {value: k, selected: i === 1}, k)));
  const mSel = h('select', {id: 'plot-metric'}, METRICS.map(([k, l]) => h('option', {value: k, selected: k === (LABEL[OBJECTIVE] ? OBJECTIVE : 'success_rate')}, l)));
  const area = h('div', {id: 'plot-area'});
  const note = h('p', {class: 'note'});
  let first = true;
  function draw() {
    const x = xSel.value, y = ySel.value === x ? '' : ySel.value;
    mSel.disabled = !y;
    area.textContent = '';
    const others = KEYS.filter((k) => k !== x && k !== y);
    note.textContent = (others.length ? 'Each point is the mean over the other swept keys (' + others.join(', ') + '). ' : '') +
      (y ? 'Colour map: viridis, ' + (higherIsBetter(mSel.value) ? 'yellow = higher = better' : 'reversed: yellow = lower = better') + '; every cell is labelled with its value. ' : 'Markers and dashes tell the series apart. ') +
      'Click a point or a cell to list its configuration\u2019s rows below.';
    const p = y ? heatmap(area, x, y, mSel.value) : lines(area, x);
    if (first) { whenReady(p); first = false; }
  }
  [xSel, ySel, mSel].forEach((e) => e.addEventListener('change', draw));
  deferred.push(draw);
  return section('plots', 'Plots', h('div', {class: 'pillbar'}, h('label', {}, 'x: ', xSel), KEYS.length > 1 ? h('label', {}, 'y: ', ySel) : null,
    KEYS.length > 1 ? h('label', {}, 'heatmap metric: ', mSel) : null), area, note);
}

function configsAt(filter) { return AGG.filter((r) => Object.entries(filter).every(([k, v]) => r[k] === v)); }

function lines(area, x) {
  const xs = valuesOf(x);
  const categorical = !xs.every((v) => typeof v === 'number');
  const series = (metrics) => metrics.filter(([k]) => LABEL[k]).map(([k], i) => ({
    x: xs, y: xs.map((v) => mean(configsAt({[x]: v}).map((r) => r[k]))), name: LABEL[k], mode: 'lines+markers',
    marker: {symbol: SYMBOLS[i], size: 7, color: PALETTE[i]}, line: {color: PALETTE[i], dash: DASHES[i], width: 2},
    customdata: xs.map((v) => { const c = configsAt({[x]: v}); return c.length === 1 ? c[0].config : null; }),
  }));
  // One panel per unit of the registry's aggregates: ratios (rates, IoU), millimetres, counts.
  const byUnit = (unit) => METRICS.filter(([k]) => AGGREGATES.has(k) && AGGREGATES.get(k).unit === unit);
  const panels = [
    ['rates and IoU', series(byUnit('')), {title: {text: 'rate / IoU'}, range: [-0.02, 1.02]}],
    ['errors', series(byUnit('mm')), {title: {text: 'target error (mm)'}, rangemode: 'tozero'}],
    ['false positives', series(byUnit('count')), {title: {text: 'per scan'}, rangemode: 'tozero'}],
  ].filter(([, traces]) => traces.length);
  const grid = h('div', {class: 'grid2'});
  area.appendChild(grid);
  const promises = panels.map(([name, traces, yaxis], i) => {
    const el = h('div', {class: 'plot sweep-plot', id: 'sweep-plot-' + i, style: 'height:340px'});
    grid.appendChild(el);
    return plot(el, traces, {title: {text: name, font: {size: 14}, x: 0.01, xanchor: 'left'}, xaxis: {title: {text: x}, type: categorical ? 'category' : '-'}, yaxis: yaxis,
      legend: {orientation: 'h', y: -0.28}, margin: {l: 60, r: 20, t: 40, b: 90}}).then(() => clickable(el));
  });
  return Promise.all(promises);
}

function heatmap(area, x, y, metric) {
  const xs = valuesOf(x), ys = valuesOf(y);
  const z = ys.map((vy) => xs.map((vx) => mean(configsAt({[x]: vx, [y]: vy}).map((r) => r[metric]))));
  const ids = ys.map((vy) => xs.map((vx) => { const c = configsAt({[x]: vx, [y]: vy}); return c.length === 1 ? c[0].config : null; }));
  const el = h('div', {class: 'plot sweep-plot', id: 'sweep-plot-0', style: 'height:' + Math.max(380, Math.min(900, 120 + 26 * ys.length)) + 'px'});
  area.appendChild(el);
  // Rates on their whole scale, so that a uniform sweep does not look like a contrast.
  const range = /rate|iou/.test(metric) ? {zmin: 0, zmax: 1} : {};
  const traces = [{type: 'heatmap', x: xs.map(String), y: ys.map(String), z: z, colorscale: 'Viridis', reversescale: !higherIsBetter(metric), ...range,
    colorbar: {title: {text: LABEL[metric] || metric}}, customdata: ids, hoverongaps: false,
    texttemplate: xs.length * ys.length <= 600 ? '%{z:.2f}' : '', hovertemplate: x + '=%{x}<br>' + y + '=%{y}<br>' + metric + ' %{z:.3f}<extra></extra>'}];
  // The best configuration, outlined (black inside white) when these two keys are all the keys.
  const best = BY_CONFIG.get(R.best_config);
  const shapes = [];
  if (best && KEYS.length === 2) {
    const i = xs.indexOf(best[x]), j = ys.indexOf(best[y]);
    for (const [color, width, inset] of [['#ffffff', 5, 0.02], ['#000000', 2, 0.02]])
      shapes.push({type: 'rect', xref: 'x', yref: 'y', x0: i - 0.5 + inset, x1: i + 0.5 - inset, y0: j - 0.5 + inset, y1: j + 0.5 - inset, line: {color: color, width: width}});
  }
  return plot(el, traces, {xaxis: {title: {text: x}, type: 'category'}, yaxis: {title: {text: y}, type: 'category'}, shapes: shapes,
    title: {text: (LABEL[metric] || metric) + (shapes.length ? ' (outlined: the best configuration by ' + OBJECTIVE + ')' : ''), font: {size: 14}, x: 0.01, xanchor: 'left'},
    margin: {l: 80, r: 20, t: 40, b: 60}, showlegend: false}).then(() => clickable(el));
}

function clickable(el) {
  if (!el.on) return;
  el.on('plotly_click', (ev) => {
    const p = ev.points && ev.points[0];
    if (p && p.customdata !== null && p.customdata !== undefined) showConfig(p.customdata);
  });
}

// --- Tables -----------------------------------------------------------------------------------

const detail = h('div', {id: 'config-detail'}, h('p', {class: 'note'}, 'Click a configuration number in the table, a point or a cell to list its rows.'));

function showConfig(c) {
  const r = BY_CONFIG.get(c);
  detail.textContent = '';
  if (!r) return;
  const rows = [];
  const n = D.rows.config ? D.rows.config.length : 0;
  for (let i = 0; i < n; i++) if (D.rows.config[i] === c) {
    const o = {};
    for (const k of Object.keys(D.rows)) o[k] = D.rows[k][i];
    rows.push(o);
  }
  const saved = new Map((SAVED.get(c) || []).map((s) => [s.member, s]));
  detail.append(h('h3', {}, 'Config ' + c + (configText(r) ? ': ' + configText(r) : '') + ' (rank ' + r.rank + ' of ' + AGG.length + ')'),
    sortableTable([
      {key: 'run', label: 'anatomy', cell: (o) => (saved.has(o.run) && saved.get(o.run).page ? h('a', {href: encodeURI(saved.get(o.run).page)}, o.run) : o.run)},
      ...runMetricColumns((o, k) => o[k]).filter((c) => c.key in (rows[0] || {})),
    ], rows, {id: 'config-rows', scroll: rows.length > 20}));
  detail.scrollIntoView({block: 'nearest'});
}

function aggregateSection() {
  const columns = [
    {key: 'rank', label: 'rank', num: true},
    {key: 'config', label: 'config', num: true, cell: (r) => h('a', {href: '#config-detail', onclick: (e) => { e.preventDefault(); showConfig(r.config); }}, String(r.config))},
    ...KEYS.map((k) => keyColumn(k, AGG[0][k])),
    {key: 'runs', label: 'runs', num: true},
    ...METRICS.map(([k, l]) => ({key: k, label: l, title: metricLabel(k, true), num: true, digits: digitsFor(k)})),
    {key: 'saved', label: 'saved runs', cell: (r) => savedLinks(r.config), value: (r) => (SAVED.get(r.config) || []).length},
  ];
  return section('aggregate', 'Aggregate per configuration (' + AGG.length + ')',
    sortableTable(columns, AGG, {id: 'aggregate-table', scroll: AGG.length > 20}), detail,
    h('p', {class: 'note'}, 'aggregate.csv has every column; results.csv every row (' + R.rows + ').'));
}

function savedSection() {
  if (!D.saved_runs.length)
    return section('saved', 'Saved runs', h('p', {}, 'No run was saved (bifurc sweep --save-runs N saves the runs of the N best configurations, each with its own page).'));
  return section('saved', 'Saved runs (' + D.saved_runs.length + ')', sortableTable([
    {key: 'config', label: 'config', num: true},
    {key: 'member', label: 'anatomy', cell: (r) => (r.page ? h('a', {href: encodeURI(r.page), class: 'saved-run-link'}, r.member) : r.member)},
    ...runMetricColumns((r, k) => r.metrics[k]),
    {key: 'dir', label: 'folder', cell: (r) => h('code', {}, r.dir)},
  ], D.saved_runs, {id: 'saved-table', scroll: D.saved_runs.length > 20}));
}

const deferred = [];

function page() {
  const def = META.definition || {};
  const sub = ['base ' + def.base, (def.params || []).map((p) => '--param ' + p).join(' '), (def.set || []).map((p) => '--set ' + p).join(' '),
    R.configurations + ' configurations \u00d7 ' + R.population + ' anatom' + (R.population === 1 ? 'y' : 'ies') + ' = ' + R.rows + ' rows'].filter((x) => x).join(' \u00b7 ');
  APP.append(...header('Sweep: ' + (def.base || D.folder), sub),
    h('nav', {class: 'toc', 'aria-label': 'sections'}, [['best', 'Best'], ['plots', 'Plots'], ['aggregate', 'Aggregate'], ['saved', 'Saved runs'], ['files', 'Files']].map(([id, t]) => h('a', {href: '#' + id}, t))),
    verdict(), bestSection(), plotsSection(), aggregateSection(), savedSection(),
    D.figures.length ? section('figures', 'Figures (gnuplot)', D.figures.map((f) => h('figure', {class: 'figure'}, h('a', {href: f}, h('img', {src: f, alt: f, loading: 'lazy'})), h('figcaption', {class: 'note'}, f)))) : null,
    D.summary ? section('summary', 'Summary', h('pre', {}, D.summary)) : null,
    section('files', 'Files', fileList(D.files, 'saved runs are on their own pages')),
    footer());
  deferred.forEach(afterLoad);
  finish();
}

page();
