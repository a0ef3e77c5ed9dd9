// Many surfaces side by side: the comparison table (sortable), RRC against a
// chosen texture metric with the least-squares line (fitted by the Rust core)
// and the seed's measured slope for reference, and the CSV export.

import init, { band_correlation, linear_fit } from '../pkg/texroll.js';

const $ = (id) => document.getElementById(id);
// The core on the page's thread, for the fit and the correlation; loaded on
// first use so that it does not compete with the worker for the first view.
let loaded = null;
const ready = () => (loaded ??= init());

/** The seed's measured slope of RRC on texture RMS: 0.78e-3 per mm (MODEL.md 3.4). */
const SEED_SLOPE_PER_MM = 0.78e-3;

const METRICS = {
  rms_mm: { label: 'RMS', unit: 'mm', digits: 3 },
  mpd_mm: { label: 'MPD', unit: 'mm', digits: 3 },
  lma_db: { label: 'L_ma', unit: 'dB re 1 µm', digits: 1 },
  lme_db: { label: 'L_me', unit: 'dB re 1 µm', digits: 1 },
};
const COLUMNS = [
  ['name', 'surface', null],
  ['rms_mm', 'RMS [mm]', 3],
  ['mpd_mm', 'MPD [mm]', 3],
  ['lma_db', 'L_ma [dB]', 1],
  ['lme_db', 'L_me [dB]', 1],
  ['rrc_total', 'RRC total', 5],
  ['rrc_texture', 'RRC texture', 5],
  ['rrc_texture_se', '± std. error', 5],
  ['speed_kmh', 'speed [km/h]', 0],
  ['status', 'status', null],
];

const surfaces = new Map(); // name → row
let sortKey = null;
let sortUp = true;

const fmt = (v, digits) => (v === null || v === undefined || !Number.isFinite(v) ? '—' : v.toFixed(digits));

/**
 * What a run was computed at, other than its surface: the tyre and the run
 * parameters of its request, less what only changes what is recorded (the
 * animation's frames, the force-map snapshots). Two rows with the same key
 * answer the same question on different surfaces.
 */
export function settingsKey(request) {
  if (!request) return null;
  const { animation_frames: _a, force_map_instants: _f, ...run } = request.run ?? {};
  return JSON.stringify({ tyre: request.tyre ?? null, run });
}

/** Adds or replaces the row of a surface (metrics and RRC, or its failure; `settings`: its settingsKey). */
export function recordSurface(name, metrics, result, failure, settings = null) {
  surfaces.set(name, {
    name,
    settings,
    rms_mm: metrics?.rms_mm ?? null,
    mpd_mm: metrics?.mpd_mm ?? null,
    lma_db: metrics?.lma_db ?? null,
    lme_db: metrics?.lme_db ?? null,
    rrc_total: result?.rrc_total ?? null,
    rrc_texture: result?.rrc_texture ?? null,
    // With more than one measured window (docs/model.md, "Noise of one run").
    rrc_texture_se: result?.rrc_texture_standard_error ?? null,
    speed_kmh: result?.speed_kmh ?? null,
    status: failure ?? (result ? (result.converged ? 'converged' : 'not converged') : 'no RRC'),
    report: metrics ?? null,
  });
  render();
}

function rows() {
  const all = [...surfaces.values()];
  if (sortKey) {
    all.sort((a, b) => {
      const [x, y] = [a[sortKey], b[sortKey]];
      const c = typeof x === 'number' && typeof y === 'number' ? x - y : String(x).localeCompare(String(y));
      return sortUp ? c : -c;
    });
  }
  return all;
}

function renderTable() {
  const head = $('compare-head');
  head.innerHTML = '';
  for (const [key, label] of COLUMNS) {
    const th = document.createElement('th');
    th.scope = 'col';
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = label;
    b.addEventListener('click', () => {
      sortUp = sortKey === key ? !sortUp : true;
      sortKey = key;
      render();
    });
    th.append(b);
    if (sortKey === key) th.setAttribute('aria-sort', sortUp ? 'ascending' : 'descending');
    head.append(th);
  }
  const body = $('compare-body');
  body.innerHTML = '';
  for (const r of rows()) {
    const tr = document.createElement('tr');
    for (const [key, , digits] of COLUMNS) {
      const td = document.createElement(key === 'name' ? 'th' : 'td');
      if (key === 'name') td.scope = 'row';
      td.dataset.col = key;
      td.textContent = digits === null ? r[key] : fmt(r[key], digits);
      tr.append(td);
    }
    body.append(tr);
  }
  $('compare-count').textContent = `${surfaces.size} surface${surfaces.size === 1 ? '' : 's'}`;
}

async function renderScatter() {
  if (!window.Plotly) return;
  const key = $('compare-metric').value;
  const m = METRICS[key];
  const pts = [...surfaces.values()].filter((r) => Number.isFinite(r[key]) && Number.isFinite(r.rrc_total));
  const traces = [
    { x: pts.map((r) => r[key]), y: pts.map((r) => r.rrc_total), text: pts.map((r) => r.name), type: 'scatter',
      mode: 'markers', name: 'surfaces', marker: { size: 10 },
      // RRC's standard error over the measured windows, where there is one.
      error_y: { type: 'data', array: pts.map((r) => r.rrc_texture_se ?? 0), visible: pts.some((r) => r.rrc_texture_se) },
      hovertemplate: `%{text}<br>${m.label} = %{x:.${m.digits}f} ${m.unit}<br>RRC = %{y:.5f}<extra></extra>` },
  ];
  let note = 'Fit needs two surfaces.';
  $('compare-fit').dataset.slope = '';
  if (pts.length >= 2) {
    await ready();
    try {
      const fit = linear_fit(new Float64Array(pts.map((r) => r[key])), new Float64Array(pts.map((r) => r.rrc_total)));
      const xs = [Math.min(...pts.map((r) => r[key])), Math.max(...pts.map((r) => r[key]))];
      traces.push({ x: xs, y: xs.map((x) => fit.intercept + fit.slope * x), type: 'scatter', mode: 'lines',
        name: 'least-squares line' });
      note = `slope ${fit.slope.toExponential(3)} per ${m.unit}, intercept ${fit.intercept.toFixed(5)}, ` +
        `R² = ${fit.r_squared.toFixed(3)}, n = ${fit.n}`;
      $('compare-fit').dataset.slope = String(fit.slope);
      if (key === 'rms_mm') {
        const mx = pts.reduce((s, r) => s + r[key], 0) / pts.length;
        const my = pts.reduce((s, r) => s + r.rrc_total, 0) / pts.length;
        traces.push({ x: xs, y: xs.map((x) => my + SEED_SLOPE_PER_MM * (x - mx)), type: 'scatter', mode: 'lines',
          line: { dash: 'dash' }, name: 'seed, measured: 0.78e-3 per mm' });
        note += '; seed measured 0.78e-3 per mm (dashed, through the mean)';
      }
    } catch (e) {
      note = `No fit: ${e}`;
    }
  }
  $('compare-fit').textContent = note;
  Plotly.react('plot-compare', traces, {
    title: { text: `RRC against ${m.label}`, font: { size: 15 } },
    margin: { l: 70, r: 15, t: 40, b: 50 },
    xaxis: { title: { text: `${m.label} [${m.unit}]` } },
    yaxis: { title: { text: 'RRC total [–]' } },
    hovermode: 'closest',
  }, { responsive: true, displaylogo: false });
}

/** Correlation of the band levels across the compared surfaces (core). */
async function renderCorrelation() {
  const reports = [...surfaces.values()].map((r) => r.report).filter(Boolean);
  const note = $('corr-note');
  if (reports.length < 3 || !window.Plotly) {
    note.textContent = 'The band-level correlation needs three surfaces or more.';
    return;
  }
  await ready();
  try {
    const c = band_correlation(reports.map(({ preview, ...rest }) => rest));
    const labels = c.bands_mm.map(String);
    Plotly.react('plot-corr', [{ z: c.matrix, x: labels, y: labels, type: 'heatmap', zmin: -1, zmax: 1,
      colorscale: 'RdBu', reversescale: true, colorbar: { title: { text: 'r' } },
      hovertemplate: '%{x} mm vs %{y} mm: r = %{z:.2f}<extra></extra>' }], {
      title: { text: 'Correlation of the band levels across the surfaces', font: { size: 15 } },
      margin: { l: 60, r: 15, t: 40, b: 50 },
      xaxis: { title: { text: 'band [mm]' }, type: 'category' },
      yaxis: { title: { text: 'band [mm]' }, type: 'category' },
    }, { responsive: true, displaylogo: false });
    note.textContent = `${reports.length} surfaces, ${labels.length} bands common to all.`;
  } catch (e) {
    note.textContent = `No correlation: ${e}`;
  }
}

function render() {
  renderTable();
  renderScatter();
  renderCorrelation();
}

/** The rows of the comparison, as shown (sorted), full precision. */
export function comparisonRows() {
  return rows();
}

/** The comparison as CSV: every surface, full precision. */
export function comparisonCsv() {
  const quote = (v) => (/[",\n]/.test(String(v)) ? `"${String(v).replaceAll('"', '""')}"` : String(v));
  const lines = [COLUMNS.map(([k]) => k).join(',')];
  // (the metrics reports stay out of the CSV: they are in the JSON export)
  for (const r of rows()) lines.push(COLUMNS.map(([k]) => quote(r[k] ?? '')).join(','));
  return lines.join('\n') + '\n';
}

export function wireCompare() {
  $('compare-metric').addEventListener('change', renderScatter);
  $('compare-csv').addEventListener('click', () => {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([comparisonCsv()], { type: 'text/csv' }));
    a.download = 'texroll-comparison.csv';
    a.click();
    URL.revokeObjectURL(a.href);
  });
  render();
}
