// A suite's page (tools/report/report.h): verdict against the baseline, the aggregate with its
// tolerances, the runs in a sortable table linking to their pages. Data: D (SuitePageData).
'use strict';

const R = D.result;
const S = D.description;  // suite.json, null for folders written before it
const B = S && S.baseline;

function resultRows() {
  const cols = D.results.columns, data = D.results.data;
  const n = data.length ? data[0].length : 0;
  const rows = [];
  for (let i = 0; i < n; i++) {
    const r = {index: i};
    cols.forEach((c, j) => (r[c] = data[j][i]));
    r.page = D.runs[i] ? D.runs[i].page : null;
    const base = B && B.runs ? B.runs[r.run] : null;
    r.regressions = base ? base.regressions : null;
    rows.push(r);
  }
  return rows;
}

const ROWS = resultRows();

function verdict() {
  const ok = ROWS.filter((r) => asBool(r.success)).length;
  const lines = [ok + ' of ' + ROWS.length + ' runs succeeded (target found, no false positive)'];
  let cls = 'neutral', badge = 'NO BASELINE';
  if (B) {
    const regs = B.regressions || [];
    const failedRuns = ROWS.filter((r) => r.regressions && r.regressions.length).length;
    // result.json's run_regressions (when bifurc suite writes them): the runs' regressions that
    // fail the suite as well as the aggregate's.
    const runRegs = R.run_checks === false ? [] : R.run_regressions || [];
    const count = regs.length + runRegs.length;
    cls = count ? 'bad' : 'ok';
    badge = count ? '\u2717 ' + count + ' REGRESSION' + (count === 1 ? '' : 'S') : '\u2713 NO REGRESSION';
    lines.push('against ' + B.file + ': ' + (regs.length ? regs.map((r) => r.text).join('; ') : 'every aggregate within its tolerance'));
    lines.push(failedRuns + ' of ' + ROWS.length + ' runs worse than in the baseline' +
      (R.run_checks === false ? ' (not checked: --no-run-checks)' : runRegs.length ? ': ' + runRegs.join(', ') : ''));
  } else {
    lines.push('no baseline was compared (bifurc suite --baseline FILE)');
  }
  return h('div', {class: 'verdict ' + cls, role: 'status', id: 'verdict'}, h('span', {class: 'badge', id: 'verdict-text'}, badge),
           h('ul', {}, lines.map((l) => h('li', {}, l))));
}

function aggregateSection() {
  const A = D.aggregate || {};
  const tol = new Map(((S && S.tolerances) || []).map((t) => [t.metric, t]));
  const regressed = new Set(((B && B.regressions) || []).map((r) => r.metric));
  // The metrics with a tolerance first, in the suite's order, then the counts.
  const keys = [...tol.keys()].filter((k) => k in A).concat(Object.keys(A).filter((k) => !tol.has(k)));
  const rows = keys.map((k) => ({metric: k, value: A[k], baseline: B && B.aggregate ? B.aggregate[k] : undefined, tol: tol.get(k)}));
  const columns = [
    {key: 'metric', label: 'aggregate', cell: (r) => h('span', {}, metricLabel(r.metric, true), ' ', h('code', {class: 'muted'}, r.metric))},
    {key: 'value', label: 'now', num: true, cell: (r) => h('span', {'data-aggregate': r.metric}, fmt(r.value, digitsFor(r.metric)))},
    {key: 'baseline', label: 'baseline', num: true, cell: (r) => (B ? fmt(r.baseline, digitsFor(r.metric)) : DASH)},
    {key: 'tol', label: 'tolerance', num: true, cell: (r) => (r.tol ? fmt(r.tol.tolerance, digitsFor(r.metric)) : DASH), value: (r) => (r.tol ? r.tol.tolerance : null)},
    {key: 'dir', label: 'worse when', cell: (r) => (r.tol ? (r.tol.higher_is_worse ? 'higher' : 'lower') : DASH), value: (r) => (r.tol ? String(r.tol.higher_is_worse) : null)},
    {key: 'status', label: 'status', cell: (r) => (!B || !r.tol ? h('span', {class: 'muted'}, DASH) : passMark(!regressed.has(r.metric), 'within', 'REGRESSED')),
     value: (r) => (regressed.has(r.metric) ? 0 : 1)},
  ];
  return section('aggregate', 'Aggregate', sortableTable(columns, rows, {id: 'aggregate-table'}),
    h('p', {class: 'note'}, 'Tolerances: how much each aggregate may get worse than the baseline before it is a regression (docs/suites.md). ' +
      (S ? '' : 'This folder has no suite.json (written by bifurc suite since issue 28): tolerances unknown.')));
}

function runsSection() {
  const insertion = (r) => (asBool(r.target_covered) === false ? DASH : asBool(r.insertion_range_empty) ? 'empty' : asBool(r.insertion_hit) ? 'hit' : 'miss');
  const columns = [
    {key: 'run', label: 'run', cell: (r) => (r.page ? h('a', {href: encodeURI(r.page), class: 'run-link'}, r.run) : h('span', {}, r.run, ' ', h('span', {class: 'muted'}, '(no page)')))},
    {key: 'scenario', label: 'scenario', cell: (r) => h('code', {}, String(r.scenario).split('/').pop()), value: (r) => r.scenario},
    // The metrics the registry gives a heading; the insertion as its outcome (hit, miss, empty).
    ...runMetricColumns((r, k) => r[k], {insertion_hit: insertion}),
    {key: 'seconds', label: 'time (s)', num: true, digits: 2},
    {key: 'baseline', label: 'vs baseline', cell: (r) => (!r.regressions ? h('span', {class: 'muted'}, DASH) : r.regressions.length ? h('span', {}, passMark(false), ' ', h('span', {class: 'note'}, r.regressions.map((x) => x.text).join('; '))) : passMark(true)),
     value: (r) => (r.regressions ? r.regressions.length : null)},
  ];
  const onlyFailing = h('input', {type: 'checkbox', id: 'only-failing'});
  const holder = h('div', {});
  const draw = () => {
    const rows = onlyFailing.checked ? ROWS.filter((r) => !asBool(r.success) || (r.regressions && r.regressions.length)) : ROWS;
    holder.textContent = '';
    holder.appendChild(sortableTable(columns, rows, {id: 'runs-table', scroll: rows.length > 25}));
  };
  onlyFailing.addEventListener('change', draw);
  draw();
  return section('runs', 'Runs (' + ROWS.length + ')', h('div', {class: 'pillbar'}, h('label', {}, onlyFailing, ' only runs that failed or regressed')), holder,
    h('p', {class: 'note'}, 'Click a column heading to sort. Each run links to its own page (runs/LABEL/seedN/report.html). Every metric of every run: results.csv.'));
}

function page() {
  const title = 'Suite: ' + (R.suite || '?');
  const sub = [S && S.file ? 'file ' + S.file : null, 'folder ' + D.folder, ROWS.length + ' runs', S && S.description ? S.description : null].filter((x) => x).join(' \u00b7 ');
  APP.append(...header(title, sub),
    h('nav', {class: 'toc', 'aria-label': 'sections'}, [['aggregate', 'Aggregate'], ['runs', 'Runs'], ['files', 'Files']].map(([id, t]) => h('a', {href: '#' + id}, t))),
    verdict(), aggregateSection(), runsSection(),
    D.summary ? section('summary', 'Summary', h('pre', {}, D.summary)) : null,
    section('files', 'Files', fileList(D.files, 'each run\u2019s files are on its page')),
    footer());
  finish();
}

page();
