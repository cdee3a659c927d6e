// What every report page shares (tools/report/report.h): the page's data, a DOM builder, number
// formats, sortable tables, the file list, the accessible colour and marker palette, and the
// "ready" signal the tests and the load-time measurement wait for.
'use strict';

// Marks for the load-time measurement (bench/report_load.sh): the page's script starts, its DOM is
// built, each chart is drawn, everything is ready.
performance.mark('bifurc:script');
const D = JSON.parse(document.getElementById('bifurc-data').textContent);
const APP = document.getElementById('app');

// Errors are shown on the page as well as in the console.
window.addEventListener('error', (e) => {
  const p = document.createElement('p');
  p.className = 'missing';
  p.textContent = 'This page hit an error while drawing: ' + e.message;
  document.body.insertBefore(p, document.body.firstChild);
});

// h('div', {class: 'x', onclick: f}, child, 'text', [more children]): an element.
function h(tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === null || v === undefined || v === false) continue;
    if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else if (k === 'html') e.innerHTML = v;
    else e.setAttribute(k, v === true ? '' : v);
  }
  for (const c of children.flat(Infinity)) {
    if (c === null || c === undefined || c === false) continue;
    e.appendChild(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return e;
}

// Same, in the SVG namespace.
function s(tag, attrs, ...children) {
  const e = document.createElementNS('http://www.w3.org/2000/svg', tag);
  for (const [k, v] of Object.entries(attrs || {})) if (v !== null && v !== undefined) e.setAttribute(k, v);
  for (const c of children.flat()) if (c) e.appendChild(c);
  return e;
}

const DASH = '\u2014';  // shown for null

// A value for people: null as a dash, booleans as yes/no, numbers with `digits` decimals
// (integers as integers).
function fmt(v, digits) {
  if (v === null || v === undefined) return DASH;
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  if (typeof v === 'number') {
    if (!isFinite(v)) return String(v);
    if (digits === undefined) return Number.isInteger(v) ? String(v) : v.toFixed(3);
    return v.toFixed(digits);
  }
  return String(v);
}

// A flag as stored: true/false in JSON, 1/0 in a CSV table; null when absent.
const asBool = (v) => (v === null || v === undefined ? null : v === 1 || v === true);

// The metric registry (pipeline/scoring/metrics.h) through the page data: each metric's label,
// table heading, unit, better direction and decimals, in the order the pages list them (the
// headline metrics first). Run metrics and aggregates are two lists (a name can be both:
// mean_iou).
const REGISTRY = D.metric_registry || {run: [], aggregate: []};
const RUN_METRICS = new Map(REGISTRY.run.map((m) => [m.name, m]));
const AGGREGATES = new Map(REGISTRY.aggregate.map((m) => [m.name, m]));

// What a reader is told a metric is (its name when the registry does not know it).
function metricLabel(key, aggregate) {
  const m = (aggregate ? AGGREGATES : RUN_METRICS).get(key);
  return m ? m.label : key;
}

// `keys` in the registry's order (run metrics or aggregates), then any others as they come.
function inRegistryOrder(keys, aggregate) {
  const order = (aggregate ? REGISTRY.aggregate : REGISTRY.run).map((m) => m.name);
  return order.filter((k) => keys.includes(k)).concat(keys.filter((k) => !order.includes(k)));
}

// A table column for each run metric the registry gives a heading, in its order: flags as
// yes/no marks, numbers with their decimals. `value(row, key)` reads a row's metric; `cells`
// draws a metric its own way (by name).
function runMetricColumns(value, cells) {
  return REGISTRY.run.filter((m) => m.column).map((m) => {
    if (cells && cells[m.name]) return {key: m.name, label: m.column, title: m.label, cell: cells[m.name], value: cells[m.name]};
    if (m.type === 'flag')
      return {key: m.name, label: m.column, title: m.label, cell: (r) => passMark(asBool(value(r, m.name)), 'yes', 'no'), value: (r) => value(r, m.name)};
    return {key: m.name, label: m.column, title: m.label, num: true, cell: (r) => fmt(value(r, m.name), m.digits === null ? undefined : m.digits),
            value: (r) => value(r, m.name)};
  });
}

// Decimals for a metric: the registry's; otherwise by its name: millimetres 2, seconds 3, rates
// and IoU 3, counts 0.
function digitsFor(key) {
  const m = RUN_METRICS.get(key) || AGGREGATES.get(key);
  if (m && m.digits !== null && m.digits !== undefined) return m.digits;
  if (/_mm$/.test(key)) return 2;
  if (/(_s|seconds)$/.test(key)) return 3;
  if (/_ms$/.test(key)) return 1;
  if (/(rate|iou|dice|chi2|per_scan)/.test(key)) return 3;
  return undefined;
}

function bytes(n) {
  if (n < 1024) return n + ' B';
  if (n < 1024 * 1024) return (n / 1024).toFixed(1) + ' KB';
  return (n / 1024 / 1024).toFixed(1) + ' MB';
}

// A mark that reads without colour: a check or a cross with its word.
function passMark(ok, yes, no) {
  return h('span', {class: ok ? 'pass' : 'fail'}, ok ? '\u2713 ' + (yes || 'pass') : '\u2717 ' + (no || 'FAIL'));
}

function section(id, title, ...children) {
  return h('section', {id: id, 'aria-labelledby': id + '-h'}, h('h2', {id: id + '-h'}, title), children);
}

// Colour-blind-safe colours (Okabe and Ito) with a marker and a dash per series, so that no
// series is told apart by colour alone.
const PALETTE = ['#0072B2', '#E69F00', '#009E73', '#CC79A7', '#56B4E9', '#D55E00', '#F0E442', '#000000'];
const SYMBOLS = ['circle', 'square', 'diamond', 'cross', 'x', 'triangle-up', 'triangle-down', 'star'];
const SYMBOLS3D = ['circle', 'square', 'diamond', 'cross', 'circle-open', 'square-open', 'diamond-open'];  // no 'x': see run.js
const DASHES = ['solid', 'dash', 'dot', 'dashdot', 'longdash', 'longdashdot'];

// A sortable table. columns: [{key, label, num, title, cell(row) -> Node|string, value(row) ->
// sort value}]; rows: objects. Header buttons sort (aria-sort tells the state); Enter and Space
// work as on any button.
function sortableTable(columns, rows, opts) {
  opts = opts || {};
  const tbody = h('tbody');
  const ths = columns.map((c, i) => {
    const th = h('th', {scope: 'col', class: c.num ? 'num' : null, title: c.title || null, 'data-key': c.key});
    th.appendChild(h('button', {class: 'sort', type: 'button', onclick: () => sortBy(i)}, c.label));
    return th;
  });
  let order = rows.map((_, i) => i), sorted = -1, ascending = true;
  const valueOf = (c, r) => (c.value ? c.value(r) : r[c.key]);
  function render() {
    tbody.textContent = '';
    const frag = document.createDocumentFragment();
    for (const i of order) {
      const r = rows[i];
      const tr = h('tr', opts.rowAttrs ? opts.rowAttrs(r) : {});
      for (const c of columns) {
        const content = c.cell ? c.cell(r) : fmt(r[c.key], c.digits);
        tr.appendChild(h('td', {class: c.num ? 'num' : null}, content));
      }
      frag.appendChild(tr);
    }
    tbody.appendChild(frag);
  }
  function sortBy(i) {
    ascending = sorted === i ? !ascending : true;
    sorted = i;
    const c = columns[i];
    const key = (v) => (v === null || v === undefined || (typeof v === 'number' && isNaN(v)) ? null : v);
    order.sort((a, b) => {
      const va = key(valueOf(c, rows[a])), vb = key(valueOf(c, rows[b]));
      if (va === null && vb === null) return a - b;
      if (va === null) return 1;  // nulls last either way
      if (vb === null) return -1;
      let cmp = typeof va === 'number' && typeof vb === 'number' ? va - vb : String(va).localeCompare(String(vb), undefined, {numeric: true});
      if (typeof va === 'boolean') cmp = (va ? 1 : 0) - (vb ? 1 : 0);
      return (ascending ? cmp : -cmp) || a - b;
    });
    ths.forEach((th, j) => (j === i ? th.setAttribute('aria-sort', ascending ? 'ascending' : 'descending') : th.removeAttribute('aria-sort')));
    render();
  }
  render();
  const table = h('table', {class: 'data', id: opts.id || null}, opts.caption ? h('caption', {class: 'note'}, opts.caption) : null,
                  h('thead', {}, h('tr', {}, ths)), tbody);
  table.sortBy = sortBy;
  return h('div', {class: opts.scroll ? 'scroll' : 'tablewrap'}, table);
}

// The folder's files as links, folders of many files folded.
function fileList(files, note) {
  const groups = new Map();
  for (const f of files) {
    const slash = f.path.lastIndexOf('/');
    const folder = slash < 0 ? '' : f.path.slice(0, slash);
    if (!groups.has(folder)) groups.set(folder, []);
    groups.get(folder).push(f);
  }
  const total = files.reduce((a, f) => a + f.bytes, 0);
  const out = h('div', {class: 'files'}, h('p', {class: 'note'}, files.length + ' files, ' + bytes(total) + (note ? '; ' + note : '')));
  for (const [folder, list] of groups) {
    const ul = h('ul', {}, list.map((f) => h('li', {}, h('a', {href: encodeURI(f.path)}, folder ? f.path.slice(folder.length + 1) : f.path), ' ', h('span', {class: 'muted'}, bytes(f.bytes)))));
    if (!folder) out.appendChild(ul);
    else if (list.length <= 12) out.append(h('h3', {}, folder + '/'), ul);
    else out.appendChild(h('details', {}, h('summary', {}, folder + '/ (' + list.length + ' files)'), ul));
  }
  return out;
}

function header(title, subtitle) {
  return [h('h1', {}, title), subtitle ? h('p', {class: 'sub'}, subtitle) : null];
}

function footer() {
  return h('footer', {}, 'Written by bifurc ' + D.bifurc_version + ' (bifurc report ' + D.folder + ' redraws it from the folder\u2019s files). ' +
    'Charts: plotly.js, from this folder; nothing is fetched from the network.');
}

// Plotly.newPlot with the options every page uses; returns its promise (or a resolved one when
// the plotting library is missing, which the page then says).
const PLOT_CONFIG = {displaylogo: false, responsive: true, toImageButtonOptions: {format: 'png'}};
// The plotting library is inline as text (report.cc), or, in the run pages of a suite or sweep, a
// shared copy in the folder above (#app data-plotting-src): compiled or loaded here, once, when the
// first chart is drawn. Resolves to false when the page has none.
let plottingLoad = null;
function loadPlotting() {
  if (typeof Plotly !== 'undefined') return Promise.resolve(true);
  if (plottingLoad) return plottingLoad;
  const t0 = performance.now();
  const done = () => {
    performance.measure('bifurc:plotting library', {start: t0, end: performance.now()});
    return typeof Plotly !== 'undefined';
  };
  const text = document.getElementById('bifurc-plotting');
  const src = APP.dataset.plottingSrc;
  if (text) {
    const script = document.createElement('script');
    script.textContent = text.textContent;
    document.head.appendChild(script);
    text.remove();
    plottingLoad = Promise.resolve(done());
  } else if (src) {
    plottingLoad = new Promise((resolve) => {
      const script = document.createElement('script');
      script.src = src;
      script.onload = () => resolve(done());
      script.onerror = () => resolve(false);
      document.head.appendChild(script);
    });
  } else {
    plottingLoad = Promise.resolve(false);
  }
  return plottingLoad;
}
function plot(el, traces, layout) {
  return loadPlotting().then((ok) => {
    if (!ok) {
      el.appendChild(h('p', {class: 'missing'}, 'plotly.js is missing from this page' + (APP.dataset.plottingSrc ? ' (expected at ' +
        APP.dataset.plottingSrc + ')' : '') + ': run tools/setup.sh, rebuild bifurc, then bifurc report DIR.'));
      return;
    }
    const base = {margin: {l: 60, r: 20, t: 30, b: 50}, font: {family: 'system-ui, DejaVu Sans, sans-serif', size: 12},
                  legend: {orientation: 'h', y: -0.2}, paper_bgcolor: '#fff', plot_bgcolor: '#fff'};
    const t0 = performance.now();
    return Plotly.newPlot(el, traces, Object.assign(base, layout || {}), PLOT_CONFIG).then((x) => {
      performance.measure('bifurc:plot ' + (el.id || '?'), {start: t0, end: performance.now()});
      el.dataset.drawn = 'true';
      return x;
    });
  });
}

// Everything the page waits for before it is ready: the first image, and the charts in view
// when the page opens. A chart further down is drawn when it comes near the view (a WebGL 3D
// scene drawn on the CPU, as in a browser without a GPU, takes seconds), and says so with
// data-drawn="true".
const PENDING = [];
const LAZY = [];
function whenReady(p) { PENDING.push(p); return p; }
function lazy(el, draw) { LAZY.push({el: el, draw: draw, promise: null}); }
function drawLazy(entry) {
  if (!entry.promise)
    entry.promise = Promise.resolve().then(entry.draw).then(() => { entry.el.dataset.drawn = 'true'; });
  return entry.promise;
}
function inView(el) {
  const r = el.getBoundingClientRect();
  return r.bottom > 0 && r.top < window.innerHeight && r.width > 0;
}

// What plots runs once the document is parsed (the plotting library's text comes after the
// page's script).
const AFTER_LOAD = [];
function afterLoad(f) { AFTER_LOAD.push(f); }
function finish() {
  performance.mark('bifurc:dom');
  const go = () => requestAnimationFrame(() => {
    for (const f of AFTER_LOAD) f();
    const visible = LAZY.filter((e) => inView(e.el)).map(drawLazy);
    const observer = new IntersectionObserver((entries) => {
      for (const x of entries) if (x.isIntersecting) drawLazy(LAZY.find((e) => e.el === x.target));
    }, {rootMargin: '200px'});
    for (const e of LAZY) observer.observe(e.el);
    Promise.all(PENDING.concat(visible)).then(() => {
      window.bifurcReadyMs = performance.now();
      performance.mark('bifurc:ready');
      document.documentElement.dataset.ready = 'true';
    }, (err) => {
      console.error('bifurc report: ' + (err && err.message ? err.message : err));
      document.documentElement.dataset.ready = 'error';
    });
  });
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', go, {once: true});
  else go();
}

// A labelled value list.
function kv(pairs) {
  return h('dl', {class: 'kv'}, pairs.filter((p) => p).map(([k, v]) => [h('dt', {}, k), h('dd', {}, v)]));
}
