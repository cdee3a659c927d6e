// A run's page (tools/report/report.h): verdict and metrics, frame viewer, 3D tracks and truth,
// detections, stage times, files. Data: D (report.cc RunPageData).
'use strict';

const R = D.result;
const M = R.metrics || {};

// Columns of a column-wise table (ColumnsJson or an object of arrays) as row objects.
function rowsOf(cols) {
  if (!cols) return [];
  const keys = Object.keys(cols);
  const n = keys.length ? cols[keys[0]].length : 0;
  const out = [];
  for (let i = 0; i < n; i++) {
    const r = {};
    for (const k of keys) r[k] = cols[k][i];
    out.push(r);
  }
  return out;
}

function verdict() {
  const ok = M.success === true;
  const reasons = [];
  if (M.target_covered === false) reasons.push('the target bifurcation was not covered by the sweep');
  else if (M.target_found) reasons.push('target found ' + fmt(M.target_bifurcation_error_mm, 2) + ' mm from its carina');
  else reasons.push('target MISSED');
  reasons.push(M.false_positives + ' false positive' + (M.false_positives === 1 ? '' : 's'));
  if (M.insertion_range_empty) reasons.push('the insertion range is empty');
  else if (M.insertion_hit !== undefined) reasons.push('insertion point ' + (M.insertion_hit ? 'inside' : 'OUTSIDE') + ' the safe range');
  reasons.push('segmentation IoU ' + fmt(M.mean_iou, 3));
  return h('div', {class: 'verdict ' + (ok ? 'ok' : 'bad'), role: 'status', id: 'verdict'},
           h('span', {class: 'badge', id: 'verdict-text'}, ok ? '\u2713 SUCCESS' : '\u2717 FAILURE'),
           h('ul', {}, reasons.map((r) => h('li', {}, r))));
}

// `keys` with `preferred` first, in its order, then any others.
function ordered(keys, preferred) {
  return preferred.filter((k) => keys.includes(k)).concat(keys.filter((k) => !preferred.includes(k)));
}
const STEP_ORDER = ['load', 'detection', 'lifting', 'tracking', 'denoising', 'interpolation', 'merging', 'bifurcation'];

// result.json `method`: BIFURC, or a method from outside with its command or function.
function methodText(m) {
  if (!m) return 'bifurc';
  const what = m.command ? m.command.join(' ') : (m.function || '');
  return m.backend + (what ? ': ' + what : '') + (m.name ? ' (' + m.name + ')' : '');
}

function metricsSection() {
  const rows = inRegistryOrder(Object.keys(M)).map((k) => h('tr', {},
    h('th', {scope: 'row'}, metricLabel(k), ' ', h('code', {class: 'muted'}, k)),
    h('td', {class: 'num', 'data-metric': k}, fmt(M[k], digitsFor(k)))));
  const seg = R.segmentation || {};
  const pipeline = R.pipeline || {};
  const info = kv([
    ['scenario', h('code', {}, R.scenario_file || DASH)],
    ['frames', String(R.frames)],
    ['segmentation', (seg.backend || DASH) + (seg.target_iou !== null && seg.target_iou !== undefined ? ' (target IoU ' + fmt(seg.target_iou, 3) + ')' : '')],
    ['method', methodText(R.method)],
    ['pipeline preset', pipeline.preset || DASH],
    ['truth target', (R.ground_truth && R.ground_truth.target) || DASH],
  ]);
  return section('metrics', 'Metrics',
    h('div', {class: 'grid2'},
      h('table', {class: 'data', id: 'metrics-table'}, h('tbody', {}, rows)),
      h('div', {}, info, D.summary ? h('details', {open: true}, h('summary', {}, 'summary.txt'), h('pre', {class: 'wrap'}, D.summary)) : null)));
}

// --- Frame viewer -------------------------------------------------------------------------

function frameViewer() {
  const F = D.frames;
  if (!F || !F.frames || !F.frames.length)
    return section('frames', 'Frames', h('p', {class: 'missing'}, 'No frame data in report_data/ (this folder was written before bifurc wrote it; run the scenario again).'));
  const frames = F.frames;
  const [W, H] = F.image_px;
  const labels = F.labels || {};
  // Detections and IoU per frame number.
  const dets = new Map();
  for (const d of rowsOf(D.detections)) {
    if (!dets.has(d.frame)) dets.set(d.frame, []);
    dets.get(d.frame).push(d);
  }
  const iou = new Map();
  const seg = rowsOf(D.segmentation);
  for (const r of seg) iou.set(r.frame, r.iou);

  const img = h('img', {id: 'frame-image', alt: 'B-mode frame', src: 'report_data/' + frames[0].image, width: W, height: H});
  const truthLayer = s('g', {id: 'layer-truth'});
  const segLayer = s('g', {id: 'layer-segmentation'});
  const detLayer = s('g', {id: 'layer-detections'});
  const svg = s('svg', {viewBox: '0 0 ' + W + ' ' + H, preserveAspectRatio: 'none', 'aria-hidden': 'true'}, segLayer, truthLayer, detLayer);
  const box = h('div', {class: 'frame-box', id: 'frame-box'}, img, svg);
  const aspect = H / W;
  box.style.height = Math.round(512 * aspect) + 'px';

  const slider = h('input', {type: 'range', id: 'frame-slider', min: 0, max: frames.length - 1, value: 0, step: 1,
                             'aria-label': 'frame', 'aria-valuetext': ''});
  const out = {
    index: h('dd', {id: 'frame-index'}), number: h('dd', {id: 'frame-number'}), time: h('dd', {id: 'frame-time'}),
    y: h('dd', {id: 'frame-y'}), iou: h('dd', {id: 'frame-iou'}), dets: h('dd', {id: 'frame-detections'}),
  };
  let current = 0, playing = null;
  const images = new Map();
  function preload(k) {
    if (k < 0 || k >= frames.length || images.has(k)) return;
    const im = new Image();
    im.src = 'report_data/' + frames[k].image;
    images.set(k, im);
  }
  function show(k) {
    k = Math.max(0, Math.min(frames.length - 1, k));
    current = k;
    const f = frames[k];
    img.src = 'report_data/' + f.image;
    slider.value = k;
    slider.setAttribute('aria-valuetext', 'frame ' + (k + 1) + ' of ' + frames.length);
    // Truth: one path per vessel, solid for arteries, dashed for veins.
    truthLayer.textContent = '';
    for (const t of f.truth) {
      const info = labels[String(t.id)] || {};
      const vein = info.kind === 'vein';
      truthLayer.appendChild(s('path', {d: t.path, fill: 'none', stroke: vein ? '#56B4E9' : '#FF4B4B', 'stroke-width': 1.6,
        'stroke-dasharray': vein ? '5 3' : null, 'vector-effect': 'non-scaling-stroke'}));
    }
    segLayer.textContent = '';
    if (f.segmentation)
      segLayer.appendChild(s('path', {d: f.segmentation, fill: 'rgba(0,158,115,0.25)', stroke: '#00D69B', 'stroke-width': 1.4,
        'stroke-dasharray': '2 2', 'fill-rule': 'evenodd', 'vector-effect': 'non-scaling-stroke'}));
    detLayer.textContent = '';
    const here = dets.get(f.frame) || [];
    for (const d of here) {
      const x = d.u_px + 0.5, y = d.v_px + 0.5, r = Math.max(d.radius_px, 1), a = Math.max(3, r * 0.6);
      detLayer.appendChild(s('circle', {cx: x, cy: y, r: r, fill: 'none', stroke: '#F0E442', 'stroke-width': 1.2, 'stroke-dasharray': '1 2', 'vector-effect': 'non-scaling-stroke'}));
      detLayer.appendChild(s('path', {d: `M${x - a} ${y} H${x + a} M${x} ${y - a} V${y + a}`, stroke: '#F0E442', 'stroke-width': 2, 'vector-effect': 'non-scaling-stroke'}));
    }
    out.index.textContent = (k + 1) + ' of ' + frames.length;
    out.number.textContent = String(f.frame);
    out.time.textContent = f.time_s.toFixed(3) + ' s';
    out.y.textContent = f.p_WI_mm[1].toFixed(2) + ' mm';
    out.iou.textContent = fmt(iou.has(f.frame) ? iou.get(f.frame) : null, 3);
    out.dets.textContent = here.length ? here.length + ' (' + here.map((d) => '(' + d.u_px.toFixed(0) + ', ' + d.v_px.toFixed(0) + ') r ' + d.radius_px.toFixed(1) + ' px').join(', ') + ')' : '0';
    for (let j = 1; j <= 3; j++) preload(k + j);
    onFrame(k, f);
  }
  function step(d) { show(current + d); }
  currentFrame = () => current;
  function play() {
    if (playing) { clearInterval(playing); playing = null; playButton.textContent = 'play'; return; }
    playButton.textContent = 'pause';
    playing = setInterval(() => { if (current >= frames.length - 1) play(); else step(1); }, 1000 / 15);
  }
  slider.addEventListener('input', () => show(Number(slider.value)));
  goToFrame = (n) => {
    let k = 0;
    frames.forEach((f, i) => { if (Math.abs(f.frame - n) < Math.abs(frames[k].frame - n)) k = i; });
    show(k);
    viewer.scrollIntoView({block: 'start'});
    viewer.focus({preventScroll: true});
  };
  const playButton = h('button', {type: 'button', onclick: play, id: 'frame-play'}, 'play');
  const controls = h('div', {class: 'controls'},
    h('button', {type: 'button', onclick: () => show(0), title: 'first frame (Home)'}, '\u00AB first'),
    h('button', {type: 'button', onclick: () => step(-1), title: 'previous frame (\u2190)'}, '\u25C0'),
    slider,
    h('button', {type: 'button', onclick: () => step(1), title: 'next frame (\u2192)'}, '\u25B6'),
    h('button', {type: 'button', onclick: () => show(frames.length - 1), title: 'last frame (End)'}, 'last \u00BB'),
    playButton);
  const viewer = h('div', {class: 'viewer', id: 'frame-viewer', tabindex: 0, 'aria-label': 'frame viewer: arrow keys step, Page Up/Down by 10, Home/End, Space plays'});
  // Keys: on the viewer and its slider (which would step on its own: handled here instead).
  viewer.addEventListener('keydown', (e) => {
    const keys = {ArrowLeft: () => step(-1), ArrowDown: () => step(-1), ArrowRight: () => step(1), ArrowUp: () => step(1),
                  PageUp: () => step(-10), PageDown: () => step(10), Home: () => show(0), End: () => show(frames.length - 1), ' ': play};
    if (e.target.tagName === 'BUTTON' && e.key === ' ') return;
    if (keys[e.key]) { e.preventDefault(); keys[e.key](); }
  });
  const toggle = (id, label, layer) => h('label', {}, h('input', {type: 'checkbox', checked: true, id: id,
    onchange: (e) => { layer.style.display = e.target.checked ? '' : 'none'; }}), ' ' + label);
  const swatch = (el) => s('svg', {width: 34, height: 14, viewBox: '0 0 34 14'}, s('rect', {width: 34, height: 14, fill: '#222'}), el);
  const legend = h('ul', {class: 'legend'},
    h('li', {}, swatch(s('path', {d: 'M2 7 H32', stroke: '#FF4B4B', 'stroke-width': 2})), 'true artery lumen (solid)'),
    h('li', {}, swatch(s('path', {d: 'M2 7 H32', stroke: '#56B4E9', 'stroke-width': 2, 'stroke-dasharray': '5 3'})), 'true vein lumen (long dashes)'),
    h('li', {}, swatch(s('path', {d: 'M2 7 H32', stroke: '#00D69B', 'stroke-width': 2, 'stroke-dasharray': '2 2'})), 'segmentation (short dashes, shaded)'),
    h('li', {}, swatch(s('path', {d: 'M12 7 H22 M17 2 V12', stroke: '#F0E442', 'stroke-width': 2})), 'BIFURC detection: + at the MEC centre, dotted circle of its radius'));
  const info = h('div', {class: 'frame-info'},
    h('dl', {}, h('dt', {}, 'frame'), out.index, h('dt', {}, 'frame number'), out.number, h('dt', {}, 'time'), out.time,
      h('dt', {title: 'y of the true image plane origin in W'}, 'y (image plane, W)'), out.y, h('dt', {}, 'IoU'), out.iou,
      h('dt', {}, 'detections'), out.dets),
    h('div', {class: 'layers'}, toggle('show-truth', 'truth', truthLayer), toggle('show-segmentation', 'segmentation', segLayer),
      toggle('show-detections', 'detections', detLayer)),
    legend,
    h('p', {class: 'note'}, 'Keys: \u2190 \u2192 step, Page Up / Page Down by 10, Home / End, Space plays. Images: ' +
      F.stored_px.join('\u00d7') + ' px JPEG of the ' + W + '\u00d7' + H + ' px segmentation grid.'));
  viewer.append(h('div', {}, box, controls), info);

  // The per-frame chart: IoU and detections; a click picks the frame.
  const chart = h('div', {class: 'plot', id: 'frame-chart', style: 'height:260px'});
  const xs = frames.map((f, k) => k + 1);
  const firstImage = new Promise((resolve) => {
    if (img.complete && img.naturalWidth) resolve();
    img.addEventListener('load', resolve, {once: true});
    img.addEventListener('error', () => resolve(), {once: true});
  });
  whenReady(firstImage);
  let chartReady = null;
  const cursor = (k) => ({type: 'line', xref: 'x', yref: 'paper', x0: k + 1, x1: k + 1, y0: 0, y1: 1, line: {color: '#D55E00', width: 2, dash: 'dot'}});
  let pendingCursor = null;
  function onFrame(k) {
    moveMarker3d(k);
    if (!chartReady) return;
    if (pendingCursor === null) requestAnimationFrame(() => { Plotly.relayout(chart, {shapes: [cursor(pendingCursor)]}); pendingCursor = null; });
    pendingCursor = k;
  }
  const drawChart = () => plot(chart, [
    {x: xs, y: frames.map((f) => (iou.has(f.frame) ? iou.get(f.frame) : null)), name: 'segmentation IoU (circles)', mode: 'lines+markers',
     marker: {symbol: 'circle', size: 4, color: PALETTE[2]}, line: {color: PALETTE[2]}},
    {x: xs, y: frames.map((f) => (dets.get(f.frame) || []).length), name: 'detections (triangles)', mode: 'markers', yaxis: 'y2',
     marker: {symbol: 'triangle-up', size: 7, color: PALETTE[0]}},
  ], {xaxis: {title: {text: 'frame'}, anchor: 'y2'}, yaxis: {title: {text: 'IoU'}, range: [0, 1.05], domain: [0.45, 1]},
      yaxis2: {title: {text: 'detections'}, domain: [0, 0.33], rangemode: 'tozero', dtick: 1, anchor: 'x'},
      shapes: [cursor(current)], margin: {l: 60, r: 20, t: 10, b: 40}, legend: {orientation: 'h', y: 1.12}}).then(() => {
        chartReady = true;
        if (chart.on) chart.on('plotly_click', (ev) => { if (ev.points && ev.points.length) show(ev.points[0].x - 1); });
      });
  lazy(chart, drawChart);
  show(0);
  return section('frames', 'Frames', viewer, chart);
}

// --- 3D view --------------------------------------------------------------------------------

let moveMarker3d = () => {};
let currentFrame = () => 0;
const deferred = [];

function view3d() {
  const el = h('div', {class: 'plot3d', id: 'tracks-3d', role: 'img', 'aria-label': '3D view of the tracks and the true vessels'});
  const traces = [];
  const groups = {truth: [], before: [], after: [], found: []};
  const traceOf = {tracking: new Map(), merged: new Map()};  // track id -> trace
  const add = (group, t) => { groups[group].push(traces.length); traces.push(t); };
  // True centrelines: arteries solid, veins dashed; one legend entry per kind.
  const C = D.centrelines;
  const shown = {};
  if (C && C.vessels)
    for (const v of C.vessels) {
      const vein = v.kind === 'vein';
      add('truth', {type: 'scatter3d', mode: 'lines', name: vein ? 'true centrelines: veins (dashed)' : 'true centrelines: arteries',
        legendgroup: vein ? 'veins' : 'arteries', showlegend: !shown[v.kind], x: v.points_mm.map((p) => p[0]), y: v.points_mm.map((p) => p[1]),
        z: v.points_mm.map((p) => p[2]), text: v.points_mm.map(() => v.name), hovertemplate: '%{text}<br>(%{x:.1f}, %{y:.1f}, %{z:.1f}) mm<extra></extra>',
        line: {color: vein ? '#56B4E9' : '#C0392B', width: 5, dash: vein ? 'dash' : 'solid'}, opacity: 0.7});
      shown[v.kind] = true;
    }
  // The truth scored against: carinas, junctions, the insertion range.
  const G = R.ground_truth || {};
  const bifs = G.bifurcations || [];
  if (bifs.length) {
    add('truth', {type: 'scatter3d', mode: 'markers', name: 'true carina', x: bifs.map((b) => b.carina_mm[0]), y: bifs.map((b) => b.carina_mm[1]),
      z: bifs.map((b) => b.carina_mm[2]), text: bifs.map((b) => b.name), hovertemplate: 'carina %{text}<extra></extra>',
      marker: {symbol: 'diamond', size: 6, color: '#C0392B', line: {color: '#000', width: 1}}});
    add('truth', {type: 'scatter3d', mode: 'markers', name: 'true centreline junction', x: bifs.map((b) => b.junction_mm[0]),
      y: bifs.map((b) => b.junction_mm[1]), z: bifs.map((b) => b.junction_mm[2]), text: bifs.map((b) => b.name),
      hovertemplate: 'junction %{text}<extra></extra>', marker: {symbol: 'circle-open', size: 6, color: '#7B241C'}});
  }
  const range = G.insertion;
  if (range && range.samples && range.samples.length) {
    const p = range.samples.map((q) => q.point_mm || q.p_mm || q.centreline_mm || q.position_mm).filter((q) => q);
    if (p.length)
      add('truth', {type: 'scatter3d', mode: 'lines', name: 'true insertion range (' + fmt(range.range_mm ? range.range_mm[0] : null, 0) + '\u2013' + fmt(range.far_mm, 0) + ' mm cranial)',
        x: p.map((q) => q[0]), y: p.map((q) => q[1]), z: p.map((q) => q[2]), line: {color: '#009E73', width: 14}, opacity: 0.45, hoverinfo: 'name'});
  }
  // Tracks: points of tracks.csv grouped by tracking track (before merging) and merged track.
  const pts = rowsOf(D.tracks);
  const by = (key) => {
    const m = new Map();
    for (const p of pts) { if (!m.has(p[key])) m.set(p[key], []); m.get(p[key]).push(p); }
    for (const list of m.values()) list.sort((a, b) => a.frame - b.frame || a.time_s - b.time_s);
    return m;
  };
  let i = 0;
  for (const [id, list] of by('source_track')) {
    add('before', {type: 'scatter3d', mode: 'lines+markers', name: 'tracks before merging', legendgroup: 'tracks-before', showlegend: i === 0,
      x: list.map((p) => p.x_mm), y: list.map((p) => p.y_mm), z: list.map((p) => p.z_mm),
      hovertemplate: 'tracking track ' + id + '<br>frame %{text}<extra></extra>', text: list.map((p) => p.frame),
      line: {color: PALETTE[i % PALETTE.length], width: 2}, marker: {size: 2, symbol: SYMBOLS3D[i % SYMBOLS3D.length], color: PALETTE[i % PALETTE.length]}, visible: false});
    traceOf.tracking.set(Number(id), traces.length - 1);
    i++;
  }
  // A merged track is its tracking tracks joined: each drawn as its own piece (they run side by
  // side through the same frames), one trace per merged track.
  i = 0;
  for (const [id, list] of by('track')) {
    const x = [], y = [], z = [], text = [];
    const pieces = new Map();
    for (const p of list) { if (!pieces.has(p.source_track)) pieces.set(p.source_track, []); pieces.get(p.source_track).push(p); }
    for (const piece of pieces.values()) {
      if (x.length) x.push(null), y.push(null), z.push(null), text.push(null);
      for (const p of piece) x.push(p.x_mm), y.push(p.y_mm), z.push(p.z_mm), text.push(p.frame);
    }
    add('after', {type: 'scatter3d', mode: 'lines', name: 'merged track ' + id + ' (' + pieces.size + ' tracking track' + (pieces.size === 1 ? '' : 's') + ')',
      legendgroup: 'tracks-after-' + id, x: x, y: y, z: z, connectgaps: false,
      hovertemplate: 'merged track ' + id + '<br>frame %{text}<extra></extra>', text: text,
      line: {color: PALETTE[i % PALETTE.length], width: 6, dash: DASHES[i % DASHES.length]}});
    traceOf.merged.set(Number(id), traces.length - 1);
    i++;
  }
  // BIFURC's findings.
  const found = R.detections || [];
  if (found.length) {
    // A cross: plotly draws 3D markers as font glyphs, and the fonts of the Debian test machine
    // have no 'x' glyph (a box is drawn instead).
    add('found', {type: 'scatter3d', mode: 'markers+text', name: 'detected bifurcation (+)', x: found.map((d) => d.position_mm[0]),
      y: found.map((d) => d.position_mm[1]), z: found.map((d) => d.position_mm[2]), text: found.map((d, k) => String(k)), textposition: 'top center',
      hovertemplate: 'detection %{text}<extra></extra>', marker: {symbol: 'cross', size: 10, color: '#000000'}});
    const ins = found.filter((d) => d.insertion_point_mm);
    if (ins.length)
      add('found', {type: 'scatter3d', mode: 'markers', name: 'insertion point (square)', x: ins.map((d) => d.insertion_point_mm[0]),
        y: ins.map((d) => d.insertion_point_mm[1]), z: ins.map((d) => d.insertion_point_mm[2]), marker: {symbol: 'square', size: 6, color: '#009E73', line: {color: '#000', width: 1}}});
  }
  // The current frame's image plane origin (follows the frame viewer).
  const frames = D.frames && D.frames.frames ? D.frames.frames : [];
  // The current frame's image (follows the frame viewer): its outline in W.
  const markerIndex = traces.length;
  const outline = (f) => { const c = f.plane_mm.concat([f.plane_mm[0]]); return {x: c.map((p) => p[0]), y: c.map((p) => p[1]), z: c.map((p) => p[2])}; };
  if (frames.length && frames[0].plane_mm)
    traces.push(Object.assign({type: 'scatter3d', mode: 'lines', name: 'current frame (image outline)', hoverinfo: 'name',
      line: {color: '#D55E00', width: 3, dash: 'dot'}}, outline(frames[0])));

  const choice = (value, label, checked) => h('label', {}, h('input', {type: 'radio', name: 'tracks-view', value: value, checked: checked,
    onchange: () => setView(value)}), ' ' + label);
  let view = 'after';
  function setView(v) {
    view = v;
    if (typeof Plotly === 'undefined' || !el.data) return;
    const vis = traces.map((_, k) => (groups.before.includes(k) ? v !== 'after' : groups.after.includes(k) ? v !== 'before' : true));
    Plotly.restyle(el, {visible: vis});
  }
  // The diagnosis's track links: the view that shows the track, the track drawn wide, the others thin.
  let highlighted = null;
  showTrack = (kind, id) => {
    const k = traceOf[kind].get(Number(id));
    el.dataset.highlighted = kind + ' ' + id;
    el.scrollIntoView({block: 'start'});
    const want = kind === 'merged' ? 'after' : 'before';
    const radio = document.querySelector('input[name=tracks-view][value=' + (view === 'both' ? 'both' : want) + ']');
    if (radio) radio.checked = true;
    highlighted = k === undefined ? null : k;
    const apply = () => {
      setView(view === 'both' ? 'both' : want);
      const tracks = groups.before.concat(groups.after);
      Plotly.restyle(el, {'line.width': tracks.map((t) => (t === highlighted ? 12 : groups.after.includes(t) ? 6 : 2)), opacity: tracks.map((t) => (highlighted === null || t === highlighted ? 1 : 0.35))}, tracks);
    };
    if (el.data) apply(); else drawLazy(LAZY.find((x) => x.el === el)).then(apply);
  };
  const ready = () => plot(el, traces, {
    scene: {aspectmode: 'data', xaxis: {title: {text: 'x (mm)'}}, yaxis: {title: {text: 'y (mm)'}}, zaxis: {title: {text: 'z (mm)'}},
            camera: {eye: {x: 1.45, y: -1.05, z: 0.75}}, domain: {x: [0.24, 1], y: [0, 1]}},
    margin: {l: 0, r: 0, t: 10, b: 0}, legend: {orientation: 'v', x: 0, y: 1, bgcolor: 'rgba(255,255,255,0.8)'},
  }).then(() => {
    if (frames.length && frames[0].plane_mm) {
      let pending = null;
      moveMarker3d = (k) => {
        if (pending === null) requestAnimationFrame(() => {
          const o = outline(frames[pending]);
          Plotly.restyle(el, {x: [o.x], y: [o.y], z: [o.z]}, [markerIndex]);
          pending = null;
        });
        pending = k;
      };
      moveMarker3d(currentFrame());
    }
  });
  lazy(el, ready);
  const notes = [];
  if (!C) notes.push('true centrelines not available (no report_data/centrelines.json)');
  return section('tracks', 'Tracks in 3D',
    h('div', {class: 'pillbar', role: 'radiogroup', 'aria-label': 'tracks shown'}, 'Tracks: ', choice('after', 'after merging', true),
      choice('before', 'before merging (tracking tracks)', false), choice('both', 'both', false)),
    el,
    h('p', {class: 'note'}, 'Frame W, mm. Drag to rotate, scroll to zoom; click a legend entry to hide it. ' + notes.join('; ')));
}

// --- Diagnosis (docs/diagnosis.md) -------------------------------------------------------

// Shows frame number `n` in the frame viewer (the nearest stored frame) and scrolls to it.
let goToFrame = () => {};
// Shows and highlights a track in the 3D view: kind 'merged' (after merging) or 'tracking'.
let showTrack = () => {};

function frameLink(n) {
  if (n === null || n === undefined) return h('span', {class: 'muted'}, DASH);
  return h('a', {href: '#frames', class: 'frame-link', 'data-frame': n, onclick: (e) => { e.preventDefault(); goToFrame(n); }}, 'frame ' + n);
}
function trackLink(kind, id) {
  return h('a', {href: '#tracks', class: 'track-link', 'data-track': id, 'data-track-kind': kind,
    onclick: (e) => { e.preventDefault(); showTrack(kind, id); }}, (kind === 'merged' ? 'merged track ' : 'track ') + id);
}
const joined = (items) => items.reduce((a, x, i) => (i ? a.concat([', ', x]) : [x]), []);
const change = (p) => (p ? h('span', {}, h('code', {}, p.key + '=' + p.value), ' (' + (p.removes ? 'removes it' : 'keeps it') +
  (p.target_found === true ? ', target found' : p.target_found === false ? ', target missed' : '') + ', ' + p.false_positives + ' false positive' + (p.false_positives === 1 ? '' : 's') + ')') : DASH);

function diagnosisSection() {
  const G = R.diagnosis;
  if (!G) return null;
  if (!G.diagnosed)
    return section('diagnosis', 'Why it failed', h('p', {class: 'missing', id: 'diagnosis-none'}, 'No diagnosis: ' + (G.note || 'no exact labels') + '.'));
  const T = G.target || {};
  const parts = [];
  // The target: the stage that lost it with its evidence, or the parts of a found target's error.
  const stage = T.stage === 'found' ? 'found' : T.stage === 'not_covered' ? 'not covered by the sweep' : 'lost at ' + T.stage;
  parts.push(h('p', {id: 'diagnosis-target'}, h('strong', {}, 'Target ' + stage + (T.why ? ': ' : '.')), T.why || ''));
  const links = [];
  for (const t of T.tracks || []) links.push(trackLink('tracking', t));
  for (const t of T.merged_tracks || []) links.push(trackLink('merged', t));
  if (links.length) parts.push(h('p', {}, 'Tracks involved: ', ...joined(links)));
  const E = T.error_parts;
  if (E)
    parts.push(kv([['pair\u2019s frames (mm)', fmt(E.pair_time_mm, 2)], ['segmentation (mm)', fmt(E.segmentation_mm, 2)], ['erosion (mm)', fmt(E.erosion_mm, 2)],
      ['track fit (mm)', fmt(E.track_fit_mm, 2)], ['pose (mm)', fmt(E.pose_mm, 2)], ['label (mm)', fmt(E.label_mm, 2)]]));
  const fr = T.frames || [];
  if (fr.length) {
    const branch = (b) => b.vessel + ': ' + b.state + (b.with ? ' with ' + b.with : '') + ' (coverage ' + fmt(b.coverage, 2) + ', IoU ' + fmt(b.region_iou, 2) +
      (b.detections && b.detections.length ? ', detection ' + b.detections.join(', ') : '') + ')';
    parts.push(h('h3', {}, 'The branches in the frames around the carina'),
      sortableTable([
        {key: 'frame', label: 'frame', num: true, cell: (r) => frameLink(r.frame)},
        {key: 'distance_mm', label: 'past the carina (mm)', num: true, digits: 1},
        {key: 'branches', label: 'branches', cell: (r) => (r.branches || []).map(branch).join('; '), value: (r) => (r.branches || []).length},
        {key: 'lost_at', label: 'lost at', cell: (r) => r.lost_at || DASH},
      ], fr, {id: 'diagnosis-trail', scroll: fr.length > 12}));
  }
  if ((T.fixes || []).length)
    parts.push(h('h3', {}, 'Changes tried'), h('ul', {id: 'diagnosis-fixes'}, T.fixes.map((p) => h('li', {}, change(p)))));
  // Every false positive.
  const F = G.false_positives || [];
  if (F.length) {
    parts.push(h('h3', {}, 'False positives'),
      sortableTable([
        {key: 'detection', label: 'detection', num: true},
        {key: 'cause', label: 'cause', cell: (r) => h('code', {'data-fp-cause': r.cause}, r.cause)},
        {key: 'vessels', label: 'vessels', cell: (r) => r.vessels.join(' \u2013 ') + (r.structure ? ' (' + r.structure + ')' : ''), value: (r) => r.vessels.join('-')},
        {key: 'tracks', label: 'tracks', cell: (r) => h('span', {}, ...joined(r.tracks.map((t) => trackLink('tracking', t)).concat(r.merged_track >= 0 ? [trackLink('merged', r.merged_track)] : []))), value: (r) => r.tracks[0]},
        {key: 'frames', label: 'frames', cell: (r) => h('span', {}, ...joined(r.frames.map(frameLink))), value: (r) => r.frames[0]},
        {key: 'distance_mm', label: 'distance (mm)', num: true, digits: 2},
        {key: 'dt_s', label: '\u0394t (s)', num: true, digits: 3},
        {key: 'smallest_change', label: 'smallest change that removes it', cell: (r) => change(r.smallest_change), value: (r) => (r.smallest_change ? r.smallest_change.relative_change : null)},
      ], F, {id: 'diagnosis-fps'}),
      h('details', {}, h('summary', {}, 'why, in words'), h('ul', {}, F.map((f) => h('li', {}, f.detection + ': ' + f.why)))));
  }
  // What each track is (majority vessel and its share).
  const tr = G.tracks || {};
  const trackRows = (kind, list) => (list || []).map((t) => Object.assign({kind: kind}, t));
  const rows = trackRows('merged', tr.merged).concat(trackRows('tracking', tr.tracking));
  if (rows.length)
    parts.push(h('details', {}, h('summary', {}, 'The vessels of every track (' + rows.length + ')'),
      sortableTable([
        {key: 'track', label: 'track', num: true, cell: (r) => trackLink(r.kind, r.track)},
        {key: 'vessels', label: 'vessels (share of points)', cell: (r) => (r.vessels || []).map((v) => v.vessel + ' ' + fmt(v.share, 2)).join(', '), value: (r) => r.vessel},
        {key: 'points', label: 'points', num: true},
        {key: 'first_frame', label: 'first', num: true, cell: (r) => frameLink(r.first_frame)},
        {key: 'last_frame', label: 'last', num: true, cell: (r) => frameLink(r.last_frame)},
      ], rows, {id: 'diagnosis-tracks', scroll: rows.length > 20})));
  parts.push(h('p', {class: 'note'}, 'From the exact labels (docs/diagnosis.md). Every region, erosion piece and detection with its vessel: ',
    h('a', {href: G.attribution || 'attribution.csv'}, G.attribution || 'attribution.csv'), '.'));
  return section('diagnosis', 'Why it ' + (M.success ? 'succeeded' : 'failed'), ...parts);
}

// --- The needle (docs/needle.md) ----------------------------------------------------------

// The needle's class in words (result.json needle.outcome).
function needleClass(N) {
  const O = N.outcome || {};
  if (O.cannulation_success) return ['ok', (N.punctured_artery || 'CFA') + ' cannulated'];
  if (O.low_stick) return ['bad', 'LOW STICK'];
  if (O.high_stick) return ['bad', 'HIGH STICK'];
  if (O.needle_miss) return ['bad', 'MISSED the artery'];
  return ['bad', 'NOT a clean cannulation'];
}

// An image with SVG layers on its pixel grid (W x H): [box, layers].
function needleImage(id, src, W, H, layers) {
  const svg = s('svg', {viewBox: '0 0 ' + W + ' ' + H, preserveAspectRatio: 'none', 'aria-hidden': 'true'}, ...layers);
  const img = h('img', {id: id + '-image', alt: id.replace('-', ' '), src: 'report_data/' + src, width: W, height: H});
  const box = h('div', {class: 'frame-box needle-box', id: id + '-box'}, img, svg);
  box.style.height = Math.round(360 * H / W) + 'px';
  box.style.width = '360px';
  return [box, img];
}

function needleSection() {
  const N = R.needle;
  if (!N) return null;
  const V = D.needle || {};
  if (!N.sent)
    return section('needle', 'The needle', h('p', {class: 'missing', id: 'needle-not-sent'},
      'Not sent: ' + ((N.plan && N.plan.not_sent) || 'no bifurcation with an insertion point') + '.'));
  const [cls, text] = needleClass(N);
  const parts = [h('div', {class: 'verdict ' + cls, id: 'needle-verdict'}, h('span', {class: 'badge', id: 'needle-class'}, text))];
  const mm = (v) => (v === null || v === undefined ? DASH : fmt(v, 1) + ' mm');
  const E = N.executed || {};
  const limit = N.cranial_limit || {};
  parts.push(kv([
    ['artery punctured', N.artery_punctured ? N.punctured_artery : 'none'],
    ['puncture to the carina', N.artery_punctured && N.puncture_to_carina_mm !== null ? mm(Math.abs(N.puncture_to_carina_mm)) + (N.puncture_to_carina_mm >= 0 ? ' cranial' : ' below (low)') : DASH],
    ['puncture to the cranial limit (' + (limit.kind || '?') + ', ' + mm(limit.cranial_of_carina_mm) + ' above the carina)',
     N.artery_punctured && N.puncture_to_cranial_limit_mm !== null ? mm(Math.abs(N.puncture_to_cranial_limit_mm)) + (N.puncture_to_cranial_limit_mm > 0 ? ' above it (high)' : ' below it') : DASH],
    ['lumens entered, in order', (N.lumens_entered || []).length ? N.lumens_entered.join(' \u2192 ') : 'none'],
    ['grazed', (N.grazed || []).length ? N.grazed.join(', ') : 'none'],
    ['vein crossed', N.vein_crossed ? 'YES' : 'no'],
    ['back wall', N.back_wall_crossed ? 'CROSSED by ' + mm(N.back_wall_overshoot_mm) : 'intact'],
    ['tip in the lumen', N.tip_in_lumen ? 'yes' : 'no'],
    ['over the femoral head', N.over_femoral_head === null ? DASH : N.over_femoral_head ? 'yes' : 'no'],
    ['advance (depth error)', mm(E.advance_mm) + ' (' + fmt(E.depth_error_mm, 2) + ' mm)'],
    ['guide', (N.plan && N.plan.bifurcation !== undefined ? 'bifurcation ' + N.plan.bifurcation + ', ' : '') + 'target depth ' + mm(N.plan && N.plan.target_depth_mm)],
  ]));
  const [W, H] = V.image_px || [0, 0];
  const row = [];
  if (V.site) {
    const labels = (D.frames && D.frames.labels) || {};
    const layers = (V.site.truth || []).map((t) => {
      const vein = (labels[String(t.id)] || {}).kind === 'vein';
      return s('path', {d: t.path, fill: 'none', stroke: vein ? '#56B4E9' : '#FF4B4B', 'stroke-width': 1.6, 'stroke-dasharray': vein ? '5 3' : null, 'vector-effect': 'non-scaling-stroke'});
    });
    if (V.site.segmentation)
      layers.push(s('path', {d: V.site.segmentation, fill: 'rgba(0,158,115,0.25)', stroke: '#00D69B', 'stroke-width': 1.4, 'stroke-dasharray': '2 2', 'fill-rule': 'evenodd', 'vector-effect': 'non-scaling-stroke'}));
    const [box] = needleImage('needle-site', V.site.image, W, H, layers);
    row.push(h('figure', {}, box, h('figcaption', {class: 'note'}, 'The site image at the insertion pose: true lumens (artery solid, vein dashed) and the segmentation (shaded) the plan was measured on.')));
  }
  const F = V.frames || [];
  if (F.length) {
    const needleLayer = s('g', {id: 'needle-outline'});
    const tipLayer = s('g', {id: 'needle-tip'});
    const [box, img] = needleImage('needle-frame', F[0].image, W, H, [needleLayer, tipLayer]);
    const slider = h('input', {type: 'range', id: 'needle-slider', min: 0, max: F.length - 1, value: F.length - 1, step: 1, 'aria-label': 'needle frame', style: 'width:360px'});
    const info = h('p', {id: 'needle-frame-info'});
    const show = (k) => {
      const f = F[k];
      img.src = 'report_data/' + f.image;
      needleLayer.textContent = '';
      if (f.needle) needleLayer.appendChild(s('path', {d: f.needle, fill: 'none', stroke: '#E69F00', 'stroke-width': 1.2, 'stroke-dasharray': '2 2', 'vector-effect': 'non-scaling-stroke'}));
      tipLayer.textContent = '';
      const [u, v] = f.tip_px;
      if (u >= -0.5 && u <= W - 0.5 && v >= -0.5 && v <= H - 0.5) {
        const x = u + 0.5, y = v + 0.5, a = 6;
        tipLayer.appendChild(s('path', {d: `M${x - a} ${y - a} L${x + a} ${y + a} M${x - a} ${y + a} L${x + a} ${y - a}`, stroke: f.in_plane ? '#F0E442' : '#CC79A7', 'stroke-width': 2, 'vector-effect': 'non-scaling-stroke'}));
      }
      info.textContent = 'frame ' + (k + 1) + ' of ' + F.length + ': advance ' + fmt(f.advance_mm, 1) + ' mm; tip at (' + fmt(u, 1) + ', ' + fmt(v, 1) + ') px, ' +
        fmt(f.elevation_mm, 2) + ' mm out of the plane (' + (f.in_plane ? 'in the slice' : 'outside the slice') + ')' + (f.needle ? '' : '; the needle does not cross this image');
    };
    slider.addEventListener('input', () => show(Number(slider.value)));
    show(F.length - 1);
    row.push(h('figure', {id: 'needle-frames'}, box, slider, info,
      h('figcaption', {class: 'note'}, 'The needle advancing at the insertion pose (', h('code', {}, '--save needle'), '): its exact label outlined (dotted orange), the true tip \u00d7 (yellow: within the slice; pink: outside it).')));
  } else {
    row.push(h('p', {class: 'note', id: 'needle-no-frames'}, 'No needle frames: run with ', h('code', {}, '--save needle'), ' to see the needle advance in the images.'));
  }
  parts.push(h('div', {class: 'grid2'}, row));
  return section('needle', 'The needle', ...parts);
}

// --- Detections, stage times, files ---------------------------------------------------------

function detectionsSection() {
  const found = R.detections || [];
  const bifs = (R.ground_truth && R.ground_truth.bifurcations) || [];
  const rows = found.map((d, k) => Object.assign({k: k}, d));
  const p3 = (p) => (p ? '(' + p.map((v) => v.toFixed(1)).join(', ') + ')' : DASH);
  const truthName = (d) => (d.false_positive || d.truth === null || d.truth === undefined ? null : String(d.truth));
  const table = found.length ? sortableTable([
    {key: 'k', label: '#', num: true},
    {key: 'time_s', label: 'time (s)', num: true, digits: 3},
    {key: 'position_mm', label: 'position (mm, W)', cell: (r) => p3(r.position_mm), value: (r) => r.position_mm[1]},
    {key: 'truth', label: 'matched truth', cell: (r) => (truthName(r) ? passMark(true, truthName(r)) : passMark(false, '', 'false positive')), value: (r) => truthName(r) || ''},
    {key: 'error_to_carina_mm', label: 'error to carina (mm)', num: true, digits: 2},
    {key: 'error_to_junction_mm', label: 'error to junction (mm)', num: true, digits: 2},
    {key: 'insertion_point_mm', label: 'insertion point (mm, W)', cell: (r) => p3(r.insertion_point_mm), value: (r) => (r.insertion_point_mm ? r.insertion_point_mm[1] : null)},
  ], rows, {id: 'detections-table'}) : h('p', {}, 'BIFURC detected no bifurcation.');
  const outcomes = ((R.score && R.score.truth) || []).map((t) => h('li', {}, (t.name || '?') + ': ' +
    (t.covered === false ? 'not covered by the sweep' : typeof t.detection === 'number' && t.detection >= 0 ? 'found by detection ' + t.detection : 'missed')));
  return section('detections', 'Detections', table, outcomes.length ? [h('h3', {}, 'True bifurcations'), h('ul', {}, outcomes)] : null);
}

function timesSection() {
  const T = R.timing_s || {};
  const cached = new Set(R.cached_stages || []);
  const stages = ordered(Object.keys(T).filter((k) => k !== 'total'), D.stage_order || []);
  const P = (R.pipeline && R.pipeline.timings_ms) || {};
  const pstages = ordered(Object.keys(P).filter((k) => k !== 'pipeline_total'), STEP_ORDER);
  const t1 = h('table', {class: 'data', id: 'stage-times'}, h('thead', {}, h('tr', {}, h('th', {}, 'stage'), h('th', {class: 'num'}, 'seconds'))),
    h('tbody', {}, stages.map((k) => h('tr', {}, h('td', {}, k), h('td', {class: 'num', 'data-stage': k}, cached.has(k) ? 'cached' : T[k].toFixed(3)))),
      h('tr', {}, h('th', {}, 'total'), h('td', {class: 'num', 'data-stage': 'total'}, fmt(T.total, 3)))));
  const t2 = h('table', {class: 'data'}, h('thead', {}, h('tr', {}, h('th', {}, 'BIFURC step'), h('th', {class: 'num'}, 'ms'))),
    h('tbody', {}, pstages.map((k) => h('tr', {}, h('td', {}, k), h('td', {class: 'num'}, fmt(P[k], 2)))),
      P.pipeline_total !== undefined ? h('tr', {}, h('th', {}, 'pipeline_total'), h('td', {class: 'num'}, fmt(P.pipeline_total, 2))) : null));
  const chart = h('div', {class: 'plot', id: 'times-chart', style: 'height:300px'});
  // Stem-and-dot chart: one line from 0 and a dot per stage (seconds, log-free so that zero shows).
  const xs = [], ys = [];
  for (const k of stages) xs.push(0, cached.has(k) ? 0 : T[k], null), ys.push(k, k, null);
  lazy(chart, () => plot(chart, [
    {x: xs, y: ys, mode: 'lines', line: {color: '#8899aa', width: 2}, hoverinfo: 'skip', showlegend: false},
    {x: stages.map((k) => (cached.has(k) ? 0 : T[k])), y: stages, mode: 'markers', name: 'wall seconds', marker: {size: 10, symbol: 'circle', color: PALETTE[0]},
     text: stages.map((k) => (cached.has(k) ? 'cached' : T[k].toFixed(3) + ' s')), hovertemplate: '%{y}: %{text}<extra></extra>'},
  ], {xaxis: {title: {text: 'wall seconds'}, rangemode: 'tozero'}, yaxis: {autorange: 'reversed', automargin: true}, margin: {l: 110, r: 20, t: 10, b: 45}, showlegend: false}));
  const counts = (R.pipeline && R.pipeline.counts) || {};
  return section('times', 'Stage times', h('div', {class: 'grid2'}, h('div', {}, t1, h('h3', {}, 'Inside BIFURC'), t2), chart),
    h('details', {}, h('summary', {}, 'pipeline counts'), kv(Object.keys(counts).map((k) => [k, fmt(counts[k])]))));
}

function figuresSection() {
  const figs = D.files.filter((f) => /^fig_.*\.png$/.test(f.path));
  if (!figs.length) return null;
  return section('figures', 'Figures (gnuplot / OpenCV)', figs.map((f) => h('figure', {class: 'figure'},
    h('a', {href: f.path}, h('img', {src: f.path, alt: f.path, loading: 'lazy'})), h('figcaption', {class: 'note'}, f.path))));
}

function page() {
  const toc = h('nav', {class: 'toc', 'aria-label': 'sections'}, [['diagnosis', 'Why'], ['metrics', 'Metrics'], ['needle', 'Needle'], ['frames', 'Frames'], ['tracks', '3D'], ['detections', 'Detections'],
    ['times', 'Stage times'], ['figures', 'Figures'], ['files', 'Files'], ['scenario', 'Scenario']].map(([id, t]) => h('a', {href: '#' + id}, t)));
  APP.append(...header('Run: ' + (R.scenario_file || D.folder), 'Folder ' + D.folder + ' \u00b7 ' + R.frames + ' frames \u00b7 bifurc ' + (R.bifurc_version || '')),
    toc, verdict(), diagnosisSection(), metricsSection(), needleSection(), frameViewer(), view3d(), detectionsSection(), timesSection(), figuresSection(),
    section('files', 'Files', fileList(D.files)),
    section('scenario', 'Resolved scenario', h('details', {}, h('summary', {}, 'scenario.resolved.yaml (bifurc run it to reproduce this run)'), h('pre', {}, D.resolved_scenario))),
    footer());
  deferred.forEach(afterLoad);
  finish();
}

page();
