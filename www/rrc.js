// The rolling-resistance part of the page: its inputs, its own worker (so
// that the metrics stay usable while a simulation runs), the progress bar
// and cancel, and the result table and plots. Every number comes from the
// Rust core (`rrc` of the wasm façade).

import { DIVERGING, purge, react } from './plots.js';
import { plotly } from './plotly.js';
import { comparisonRows, recordRun, settingsKey } from './compare.js';
import { answerCancelled, answerDone, answerFailed, answerMetrics, setVerdict } from './state.js';
import { inPageWords } from './words.js';
import { WorkerJob } from './job.js';
import { checkNumber } from './field.js';
import { lap, timings } from './timing.js';
import { download } from './params.js';
import { comparableMetrics, plotHeightMap } from './surface.js';
import { flexibleRoad } from './road.js';
import { showAnimation, wireAnimation } from './animation.js';
import { PARAMETERS } from './parameters.js';
import { parseDecimal, rrcText, sig } from './format.js';

const $ = (id) => document.getElementById(id);

/**
 * The page's model fields: each a parameter of the table (www/parameters.js,
 * generated from src/request/table.rs), and the flag's value per unit the
 * page shows (G in MPa, the load tolerance in %). Limits, defaults and
 * tooltips come from the table; the core checks the same ranges.
 */
const MODEL_FIELDS = {
  speed: { flag: 'speed-kmh', label: 'Speed' },
  load: { flag: 'load-n', label: 'Load' },
  inflation: { flag: 'inflation-kpa', label: 'Inflation pressure' },
  'belt-alpha': { flag: 'belt-alpha-per-s', label: 'Belt damping α' },
  'belt-zeta': { flag: 'belt-damping-ratio', label: 'Belt damping ratio ζ', optional: true },
  'block-length': { flag: 'block-length-mm', label: 'Block length' },
  'block-elements': { flag: 'elements-per-block', label: 'Elements per block' },
  // Eight columns of the page's tread must fit the 180 mm belt.
  'block-width': { flag: 'block-width-mm', label: 'Block width', max: 22 },
  'block-height': { flag: 'block-height-mm', label: 'Block height' },
  voids: { flag: 'void-elements', label: 'Void length' },
  stagger: { flag: 'column-stagger-elements', label: 'Block stagger' },
  // The page's tread has eight columns.
  ribs: { flag: 'rib-columns', label: 'Centre rib', max: 8 },
  'tread-k': { flag: 'tread-stiffness-n-per-m', label: 'Element stiffness k_l' },
  'tread-d': { flag: 'tread-damping-ns-per-m', label: 'Element damping d' },
  'tread-eta': { flag: 'tread-loss-factor', label: 'Tread loss factor η', optional: true },
  'indent-eta': { flag: 'indentation-loss-factor', label: 'Indentation loss factor η', optional: true },
  'tread-g': { flag: 'shear-modulus-pa', perPage: 1e6, label: 'Shear modulus G' },
  'rrc-smooth': { flag: 'rrc-smooth', label: 'Smooth-road RRC' },
  nt: { flag: 'nt', label: 'Elements per step n_t' },
  revolutions: { flag: 'max-revolutions', label: 'Revolutions at most' },
  windows: { flag: 'windows', label: 'Measured windows' },
  'unevenness-cutoff': { flag: 'unevenness-cutoff-mm', label: 'Unevenness cut-off' },
  'load-tolerance': { flag: 'load-tolerance', perPage: 0.01, label: 'Load tolerance' },
  'segment-length': { flag: 'segment-length-m', label: 'Segment length' },
};

/**
 * The tyre's construction, the table's group `tyre`: its fields are made
 * from the table (buildConstructionFields), ids `tyre-<flag>`, so that a
 * row added to the table is a field of the page.
 */
const CONSTRUCTION = PARAMETERS.filter((p) => p.group === 'tyre');
const constructionId = (p) => `tyre-${p.flag}`;
const sentence = (s) => s.charAt(0).toUpperCase() + s.slice(1);
for (const p of CONSTRUCTION) MODEL_FIELDS[constructionId(p)] = { flag: p.flag, label: sentence(p.label) };

const TABLE = Object.fromEntries(PARAMETERS.filter((p) => p.flag).map((p) => [p.flag, p]));
const tidy = (v) => Number(v.toPrecision(12));

/**
 * `v × scale`, by division by the whole inverse for a scale below 1, as the
 * core's `request::scaled`: a decimal input gives the double nearest it,
 * so a default request equals the bundled tyre's spec.
 */
const scaled = (v, scale) => (scale < 1 ? v / Math.round(1 / scale) : v * scale);

/** A field value (page unit) as the request's (field unit), and back. */
function toRequest(id, v) {
  const f = MODEL_FIELDS[id];
  return scaled(scaled(v, f.perPage ?? 1), TABLE[f.flag].scale);
}
function toPage(id, v) {
  const f = MODEL_FIELDS[id];
  return tidy(v / TABLE[f.flag].scale / (f.perPage ?? 1));
}

/** Each field's limits in the page's unit, from the table. */
export const RRC_LIMITS = Object.fromEntries(
  Object.entries(MODEL_FIELDS).map(([id, f]) => {
    const p = TABLE[f.flag];
    return [id, { min: toPage(id, p.min), max: f.max ?? toPage(id, p.max), label: f.label, integer: p.integer, even: p.even, optional: f.optional }];
  }),
);

/** The construction's inputs, one per row of the table's group `tyre`; the ring's in a fieldset of their own. */
function buildConstructionFields() {
  for (const p of CONSTRUCTION) {
    const id = constructionId(p);
    if ($(id)) continue;
    const box = $(p.field.startsWith('tyre.tyre.ring.') ? 'construction-ring-fields' : 'construction-fields');
    const label = Object.assign(document.createElement('label'), { htmlFor: id });
    label.textContent = `${sentence(p.label)} [${p.flag_unit === '-' ? '–' : p.flag_unit}]`;
    const input = Object.assign(document.createElement('input'), { id, type: 'text', inputMode: 'decimal', autocomplete: 'off' });
    input.setAttribute('step', 'any');
    input.setAttribute('aria-describedby', `${id}-msg`);
    const msg = Object.assign(document.createElement('span'), { id: `${id}-msg`, className: 'field-msg' });
    msg.setAttribute('role', 'alert');
    box.append(label, input, msg);
  }
}

/** The inputs' value, min, max, step and tooltip from the table (before the URL's parameters apply). */
export function describeRrcFields() {
  buildConstructionFields();
  for (const [id, lim] of Object.entries(RRC_LIMITS)) {
    const p = TABLE[MODEL_FIELDS[id].flag];
    const el = $(id);
    el.dataset.flag = MODEL_FIELDS[id].flag;
    el.min = String(lim.min);
    el.max = String(lim.max);
    if (p.integer) el.step = id === 'ribs' ? '2' : '1';
    // The default as the input's own (defaultValue): 'back to the defaults' reads it.
    if (p.default !== null) {
      el.defaultValue = String(toPage(id, p.default));
      el.value = el.defaultValue;
    }
    const shown = el.labels?.[0]?.textContent.match(/\[(.*)\]/)?.[1] ?? '';
    const unit = shown === '–' ? '' : shown;
    const d = p.default === null ? 'unset' : `${toPage(id, p.default)}${unit ? ` ${unit}` : ''}`;
    el.title = `${p.help} Default ${d} (${p.source}). Range ${lim.min}-${lim.max}${unit ? ` ${unit}` : ''}.`;
    if (el.labels?.[0]) el.labels[0].title = el.title;
  }
}

/** Sets `value` at a dotted path of `object`, making the parts on the way. */
function setPath(object, path, value) {
  const parts = path.split('.');
  const last = parts.pop();
  let at = object;
  for (const k of parts) at = at[k] ??= {};
  at[last] = value;
}

let job = null;

/** Frames of one tread block's passage the page asks for, to animate the patch (consecutive steps when they fit). */
export const ANIMATION_FRAMES = 96;

export function cancelRrc() {
  job?.cancel();
}

function field(id) {
  return checkNumber(id, RRC_LIMITS[id]);
}

/** The text of the tyre property file chosen on the page (null: the built-in tyre). */
let tyreFile = null;
let tyreFileName = '';

/** Largest property file the core takes (src/tyre/fitted.rs, MAX_PROPERTY_FILE_BYTES). */
const MAX_TYRE_FILE_BYTES = 1 << 20;

/** Wires the tyre-file input: its text goes in the request's tyre.file. */
export function setupTyreFile() {
  const input = $('tyre-file');
  const msg = $('tyre-file-msg');
  const clear = $('tyre-file-clear');
  input.addEventListener('change', async () => {
    const file = input.files?.[0];
    if (!file) return;
    if (file.size > MAX_TYRE_FILE_BYTES) {
      tyreFile = null;
      msg.classList.remove('ok');
      msg.textContent = `${file.name} is ${(file.size / 2 ** 20).toFixed(1)} MiB; a property file may be at most 1 MiB.`;
      return;
    }
    tyreFile = await file.text();
    tyreFileName = file.name;
    msg.classList.add('ok');
    msg.textContent = `${file.name}: the tyre of this property file (a ring on its sidewalls) runs next.`;
    clear.hidden = false;
  });
  clear.addEventListener('click', () => {
    tyreFile = null;
    input.value = '';
    msg.textContent = '';
    clear.hidden = true;
  });
}

/**
 * The field whose law a given field replaces (the table's either/or pairs,
 * `excludes`: the tread's loss factor η in place of the damper d), or null.
 * The request names one law of a pair; the core refuses both.
 */
function replacedBy(id) {
  const flag = MODEL_FIELDS[id].flag;
  const other = Object.keys(MODEL_FIELDS).find((o) => TABLE[MODEL_FIELDS[o].flag].excludes === flag);
  return other !== undefined && $(other).value.trim() !== '' ? other : null;
}

/** Marks each field a given law replaces as not used, so the page shows what runs. */
function markReplaced() {
  for (const id of Object.keys(MODEL_FIELDS)) {
    const by = replacedBy(id);
    const msg = $(`${id}-msg`);
    $(id).disabled = by !== null;
    if (by !== null) {
      msg.textContent = `Not used: “${RRC_LIMITS[by].label}” takes its place.`;
      msg.dataset.replaced = 'yes';
    } else if (msg.dataset.replaced === 'yes') {
      msg.textContent = '';
      msg.dataset.replaced = '';
    }
  }
}

/** The request of the inputs, or null (with messages beside the fields). */
export function readRrcRequest(analysis) {
  markReplaced();
  const used = Object.keys(RRC_LIMITS).filter((id) => replacedBy(id) === null);
  const f = Object.fromEntries(used.map((id) => [id, field(id)]));
  if (Object.values(f).some((x) => !x.ok)) return null;
  const request = {
    analysis: { ...analysis, preview_points: 0 },
    tyre: { tyre: { belt_edges: $('tyre-preset').value }, ...(tyreFile === null ? {} : { file: tyreFile }) },
    run: {
      flexible_road: flexibleRoad(),
      // One block's passage through the patch, for its animation (the
      // physics is the same at any number; the CLI's --animation-frames).
      animation_frames: ANIMATION_FRAMES,
    },
    wheel_path_mm: $('wheel-path').value.trim() === '' ? null : parseDecimal($('wheel-path').value),
  };
  for (const [id, { value }] of Object.entries(f)) {
    if (value === null) continue;
    // A field left at its default sends the table's own number: a default
    // of many digits (the ring's) shown rounded must still be the default,
    // which a property file's value replaces (TyreSpec::resolved).
    const p = TABLE[MODEL_FIELDS[id].flag];
    const atDefault = p.default !== null && $(id).value.trim() === $(id).defaultValue;
    setPath(request, p.field, atDefault ? p.default : toRequest(id, value));
  }
  if (!$('unevenness').checked) request.unevenness_cutoff_mm = null;
  // A smooth-road RRC typed in is the run's, over a tyre file's moment.
  if ($('rrc-smooth').value !== $('rrc-smooth').defaultValue) request.run.smooth_rrc_source = 'constant';
  return request;
}

const fmt = (v, digits) => (v === null || v === undefined || !Number.isFinite(v) ? '—' : v.toFixed(digits));

/**
 * An RRC as the page shows it: a number only for a run that is a result
 * (the core's `failure` is null). A texture part within the core's rounding
 * tolerance below zero (|RRC| < 1e-6, docs/model.md) shows as 0; anything
 * further below is a failure (`RunResult::failure_reason`) and never
 * reaches here as a number.
 */
const fmtRrc = (r, v) => (r.failure ? 'not a result' : rrcText(v < 0 && v > -1e-6 ? 0 : v));

/** Where a run's smooth-road RRC came from, in words. */
const smoothSource = (r) => (r.rrc_smooth_from_file
  ? "The tyre property file's rolling-resistance moment at this load, inflation and speed (QSY1-QSY8)"
  : 'The field Smooth-road RRC');

function renderTable(r) {
  const set = (key, text) => {
    document.querySelector(`[data-rrc="${key}"]`).textContent = text;
  };
  set('rrc_total', fmtRrc(r, r.rrc_total));
  set('rrc_texture', fmtRrc(r, r.rrc_texture));
  set('rrc_texture_standard_error', r.failure || r.rrc_texture_standard_error == null ? '—' : rrcText(r.rrc_texture_standard_error));
  set('rrc_smooth', rrcText(r.rrc_smooth));
  document.querySelector('[data-rrc="rrc_smooth"]').title = smoothSource(r);
  set('power_w', r.failure ? '—' : fmt(r.power_w, 1));
  set('road_power_w', r.failure ? '—' : r.energy.road.input_w === 0 ? 'rigid road' : fmt(r.road_power_w, 1));
  set('mean_contact_force_n', fmt(r.mean_contact_force_n, 0));
  set('revolutions', `${fmt(r.revolutions, 2)} (${fmt(r.measured_revolutions, 2)} measured)`);
  set('time_step_ms', fmt(r.time_step_s * 1e3, 4));
  set('converged', r.converged ? 'yes'
    : `no: ${r.unconverged_steps} steps, load ${r.load_converged ? 'met' : 'missed'}${r.grid_clear ? '' : `, texture met the grid edge (${fmt(r.max_edge_force_n, 1)} N)`}`);
  const u = r.unevenness;
  set('unevenness', u ? `RMS ${fmt(u.removed_rms_mm, 3)}, peak-to-valley ${fmt(u.removed_peak_to_valley_mm, 2)} (λ > ${u.cutoff_mm} mm)` : 'filter off');
  const failure = $('rrc-failure');
  failure.hidden = !r.failure;
  failure.textContent = r.failure
    ? `This run did not converge, so its rolling resistance is not a result and is left out of the comparison: ${inPageWords(r.failure)}. The plots below show what happened.`
    : '';
}

const SEGMENT_COLUMNS = ['start_m', 'end_m', 'mpd_mm', 'rms_mm', 'rrc_texture', 'rrc_texture_standard_error',
  'mean_contact_force_n', 'load_error', 'converged'];

/** A segment's cells; a segment that did not converge has no RRC. */
function segmentCells(s) {
  return [fmt(s.start_m, 2), fmt(s.end_m, 2), fmt(s.mpd_mm, 3), fmt(s.rms_mm, 3),
    s.converged ? fmt(s.rrc_texture, 5) : 'not a result',
    s.converged && s.rrc_texture_standard_error != null ? fmt(s.rrc_texture_standard_error, 5) : '—',
    `${(100 * s.load_error).toFixed(2)} %`, s.converged ? 'yes' : 'no'];
}

/** An MPD axis range about `values`, at least 0.2 mm wide. */
function mpdRange(values) {
  const v = values.filter(Number.isFinite);
  if (!v.length) return undefined;
  const [lo, hi] = [Math.min(...v), Math.max(...v)];
  const half = Math.max((hi - lo) * 0.6, 0.1);
  const mid = (lo + hi) / 2;
  return [Math.max(0, mid - half), mid + half];
}

/** The segments of a profile rolled along once: table and plot along the road. */
function renderAlong(r) {
  const section = $('along');
  const segments = r.segments ?? [];
  section.hidden = segments.length === 0;
  if (!segments.length) return;
  $('segments').tBodies[0].replaceChildren(...segments.map((s) => {
    const tr = document.createElement('tr');
    for (const text of segmentCells(s)) {
      const td = document.createElement('td');
      td.textContent = text;
      tr.append(td);
    }
    if (!s.converged) tr.classList.add('outside');
    return tr;
  }));
  $('segments-csv').onclick = () => download('segments.csv', [SEGMENT_COLUMNS.join(','), ...segments.map((s) =>
    SEGMENT_COLUMNS.map((k) => (k.startsWith('rrc') && !s.converged ? '' : (s[k] ?? ''))).join(','))].join('\n') + '\n', 'text/csv');
  if (!window.Plotly) return;
  const mid = segments.map((s) => (s.start_m + s.end_m) / 2);
  const width = segments.map((s) => s.end_m - s.start_m);
  react('plot-along', [
    { x: mid, y: segments.map((s) => (s.converged ? s.rrc_texture : null)), width, type: 'bar', name: 'RRC texture',
      error_y: { type: 'data', array: segments.map((s) => s.rrc_texture_standard_error ?? 0) },
      hovertemplate: '%{x:.1f} m<br>RRC texture %{y:.5f}<extra></extra>' },
    { x: mid, y: segments.map((s) => s.mpd_mm), type: 'scatter', mode: 'lines+markers', name: 'MPD [mm]', yaxis: 'y2',
      hovertemplate: '%{x:.1f} m<br>MPD %{y:.2f} mm<extra></extra>' },
  ], {
    title: { text: 'RRC texture and MPD per segment along the road', font: { size: 15 } },
    margin: { l: 70, r: 70, t: 40, b: 50 },
    xaxis: { title: { text: 'position along the road [m]' } },
    yaxis: { title: { text: 'RRC texture [–]' } },
    // MPD to two decimals (its precision), over at least ±0.1 mm: segments of
    // equal MPD would otherwise get ticks of seven digits.
    yaxis2: { title: { text: 'MPD [mm]' }, overlaying: 'y', side: 'right', tickformat: '.2f', showgrid: false,
      range: mpdRange(segments.map((s) => s.mpd_mm)) },
    bargap: 0.05,
  }, { responsive: true, displaylogo: false });
}

/** The smooth-road footprint of the run's tyre (the core's tyre summary). */
function renderFootprint(f) {
  document.querySelector('[data-footprint="columns"]').textContent = f.column_load_n.map((v) => v.toFixed(0)).join(', ');
  const rows = [
    ['Patch length', fmt(f.patch_length_mm, 1), 'mm'],
    ['Patch width', fmt(f.patch_width_mm, 0), 'mm'],
    ['Mean pressure', fmt(f.mean_pressure_kpa, 0), 'kPa'],
    ['Peak pressure', fmt(f.peak_pressure_kpa, 0), 'kPa'],
    ['Deflection', fmt(f.deflection_mm, 2), 'mm'],
    ['Vertical stiffness', fmt(f.vertical_stiffness_kn_per_m, 0), 'kN/m'],
  ];
  const anchors = f.anchors.map((a) => [a.quantity, fmt(a.value, 2), a.unit, `${a.low}-${a.high}`, a.holds ? 'yes' : 'no']);
  const body = document.querySelector('#footprint tbody');
  body.replaceChildren(...[...rows.map((r) => [...r, '', '']), ...anchors].map((cells) => {
    const tr = document.createElement('tr');
    cells.forEach((text, k) => {
      const cell = document.createElement(k === 0 ? 'th' : 'td');
      if (k === 0) cell.scope = 'row';
      cell.textContent = text;
      tr.append(cell);
    });
    if (cells[4] === 'no') tr.classList.add('outside');
    return tr;
  }));
  renderAgainstFile(f.against_file ?? []);
}

/** A tyre from a property file beside the file's own values (the core's `against_file`). */
function renderAgainstFile(rows) {
  $('footprint-file').hidden = rows.length === 0;
  $('footprint-against-file').tBodies[0].replaceChildren(...rows.map((r) => {
    const tr = document.createElement('tr');
    const digits = Math.abs(r.file) < 0.1 ? 4 : 1;
    const quantity = document.createElement('th');
    quantity.scope = 'row';
    const keys = document.createElement('span');
    keys.className = 'keys';
    keys.textContent = r.keys;
    quantity.append(`${r.quantity} [${r.unit}]`, keys);
    tr.append(quantity, ...[fmt(r.texroll, digits), fmt(r.file, digits), fmt(r.texroll / r.file, 2)].map((text) => {
      const cell = document.createElement('td');
      cell.textContent = text;
      return cell;
    }));
    return tr;
  }));
}

/** The smooth-road load along the patch (per row) and across it (per column). */
function plotFootprint(f) {
  if (!window.Plotly) return;
  react(
    'plot-footprint',
    [
      { x: f.row_x_mm, y: f.row_load_n, type: 'scatter', mode: 'lines+markers', name: 'per row', xaxis: 'x', yaxis: 'y',
        hovertemplate: 'x = %{x:.1f} mm<br>%{y:.1f} N<extra>row</extra>' },
      { x: f.column_y_mm, y: f.column_load_n, type: 'bar', name: 'per column', xaxis: 'x2', yaxis: 'y2',
        hovertemplate: 'y = %{x:.0f} mm<br>%{y:.0f} N<extra>column</extra>' },
    ],
    {
      title: { text: 'Smooth-road load along the patch and across it', font: { size: 15 } },
      grid: { rows: 1, columns: 2, pattern: 'independent' },
      margin: { l: 60, r: 15, t: 40, b: 50 },
      // The leading edge on the left, as on the force map and the animation.
      xaxis: { title: { text: 'x along the road [mm] (leading edge left)' }, autorange: 'reversed' },
      yaxis: { title: { text: 'load per row [N]' } },
      xaxis2: { title: { text: 'y from the centre line [mm]' } },
      yaxis2: { title: { text: 'load per column [N]' } },
      showlegend: false,
    },
    { responsive: true, displaylogo: false },
  );
}

function renderPlots(r) {
  if (!window.Plotly) return;
  const cfg = { responsive: true, displaylogo: false };
  const layout = (title, x, y) => ({
    title: { text: title, font: { size: 15 } },
    margin: { l: 60, r: 15, t: 40, b: 50 },
    xaxis: { title: { text: x } },
    yaxis: { title: { text: y } },
    hovermode: 'closest',
  });
  const h = r.histories;
  react(
    'plot-block',
    [{ x: h.block_t_over_trev, y: h.block_force_n, type: 'scatter', mode: 'lines', name: 'block',
       hovertemplate: 't/T = %{x:.4f}<br>F = %{y:.1f} N<extra></extra>' }],
    layout('Contact force of one tread block through the patch', 't / T_rev [–]', 'force [N]'),
    cfg,
  );
  const t0 = h.measured_time_s[0] ?? 0;
  const ms = h.measured_time_s.map((t) => (t - t0) * 1e3);
  react(
    'plot-node',
    [
      { x: ms, y: h.node_belt_m.map((v) => v * 1e3), type: 'scatter', mode: 'lines', name: 'belt x₂' },
      { x: ms, y: h.node_tip_m.map((v) => v * 1e3), type: 'scatter', mode: 'lines', name: 'tread tip x₁' },
    ],
    layout('Belt and tread displacement at the patch centre', 'time in the measured window [ms]', 'height [mm]'),
    cfg,
  );
  renderForceMap(r, 0);
  react(
    'plot-total',
    [{ x: h.time_s.map((t) => t * 1e3), y: h.total_force_n, type: 'scatter', mode: 'lines', name: 'ΣF' }],
    layout('Total contact force (load control, then the measured window)', 'time [ms]', 'force [N]'),
    cfg,
  );
}

/**
 * The texture power's parts by mechanism, W: belt, tread elements and local
 * indentation each beyond their smooth-road share, road.
 */
export function energyParts(r) {
  const e = r.energy;
  return [
    ['belt damping', e.belt_damping_w],
    ['tread elements beyond the smooth road', e.tread_damping_w - e.tread_smooth_road_w],
    ['local indentation beyond the smooth road', (e.indentation_damping_w ?? 0) - (e.indentation_smooth_road_w ?? 0)],
    ['flexible road', r.road_power_w ?? 0],
  ];
}

/** Where the energy goes: the parts of the texture power, and per node. */
function renderEnergy(r) {
  const section = $('energy');
  section.hidden = !!r.failure;
  if (r.failure) return;
  const nv = r.load_n * r.speed_kmh / 3.6;
  const parts = energyParts(r);
  const rows = [...parts, ['texture power (total)', r.power_w]];
  $('energy-parts').tBodies[0].replaceChildren(...rows.map(([name, w], k) => {
    const tr = document.createElement('tr');
    const share = r.power_w ? `${fmt(100 * w / r.power_w, 1)}` : '—';
    tr.innerHTML = `<th scope="row">${name}</th><td data-energy="${k}" data-value="${w}">${fmt(w, 2)}</td><td data-share="${k}">${share}</td><td>${(w / nv).toExponential(3)}</td>`;
    return tr;
  }));
  if (!window.Plotly) return;
  const cfg = { responsive: true, displaylogo: false };
  react('plot-energy', [{ x: parts.map((p) => p[0]), y: parts.map((p) => p[1]), type: 'bar',
    text: parts.map((p) => `${fmt(p[1], 1)} W`), hovertemplate: '%{x}<br>%{y:.2f} W<extra></extra>' }], {
    title: { text: `Texture power ${fmt(r.power_w, 1)} W by where it is dissipated`, font: { size: 15 } },
    margin: { l: 60, r: 15, t: 40, b: 90 }, yaxis: { title: { text: 'power [W]' } },
  }, cfg);
  const h = r.histories;
  const [rows_, columns] = [r.contact_rows, r.contact_columns];
  if (h.node_power_w.length !== rows_ * columns) return;
  const z = Array.from({ length: columns }, (_, c) => Array.from({ length: rows_ }, (_, row) => h.node_power_w[row * columns + c]));
  react('plot-node-power', [{ z, type: 'heatmap', colorscale: DIVERGING, zmid: 0, colorbar: { title: { text: 'P [W]' } },
    hovertemplate: 'row %{x}<br>column %{y}<br>%{z:.3f} W<extra></extra>' }], {
    title: { text: 'Power fed in at each node of the patch', font: { size: 15 } },
    margin: { l: 60, r: 15, t: 40, b: 50 },
    xaxis: { title: { text: 'row (leading edge at 0)' } }, yaxis: { title: { text: 'column across the tread' } },
  }, cfg);
}

let lastResult = null;

/** The contact-force map of the patch at snapshot k of the measured window. */
function renderForceMap(r, k) {
  lastResult = r;
  const h = r.histories;
  const slider = $('map-instant');
  slider.max = Math.max(0, h.force_maps_n.length - 1);
  slider.value = k;
  if (!h.force_maps_n.length || !window.Plotly) return;
  const [rows, columns] = [r.contact_rows, r.contact_columns];
  const z = Array.from({ length: columns }, (_, c) => Array.from({ length: rows }, (_, row) => h.force_maps_n[k][row * columns + c]));
  const t = (h.force_map_time_s[k] - h.measured_time_s[0]) * 1e3;
  $('map-label').textContent = `t = ${t.toFixed(1)} ms into the measured window`;
  react(
    'plot-map',
    [{ z, type: 'heatmap', colorscale: 'Viridis', zmin: 0, colorbar: { title: { text: 'F [N]' } },
       hovertemplate: 'row %{x} (from the leading edge)<br>column %{y}<br>F = %{z:.1f} N<extra></extra>' }],
    {
      title: { text: 'Contact force of each node of the patch', font: { size: 15 } },
      margin: { l: 60, r: 15, t: 40, b: 50 },
      xaxis: { title: { text: 'row (leading edge at 0, the road moves to the right)' } },
      yaxis: { title: { text: 'column across the tread' } },
    },
    { responsive: true, displaylogo: false },
  );
}

/**
 * The answer first: the run's RRC and the surface's key metrics at the top
 * of the page, and a one-line verdict against the surfaces computed so far.
 */
function renderAnswer(name, r, metrics, settings) {
  const set = (key, text) => {
    document.querySelector(`[data-answer="${key}"]`).textContent = text;
  };
  answerDone(name);
  set('rrc_total', fmtRrc(r, r.rrc_total));
  set('rrc_texture', fmtRrc(r, r.rrc_texture));
  set('rrc_smooth', rrcText(r.rrc_smooth));
  document.querySelector('[data-answer="rrc_smooth"]').title = smoothSource(r);
  set('converged', r.converged ? 'yes' : 'no: not a result');
  answerMetrics(comparableMetrics(metrics) ?? {});
  if (r.failure) {
    setVerdict(`This run did not converge, so it has no rolling resistance to compare: ${inPageWords(r.failure)}.`, true);
    return;
  }
  // Against surfaces run at the same settings only (tyre, tread, speed,
  // load, run parameters): another setting is another question.
  const computed = comparisonRows().filter((q) => q.name !== name && Number.isFinite(q.rrc_total));
  const others = computed.filter((q) => q.settings_key === settings);
  if (!others.length) {
    setVerdict(computed.length
      ? `No other surface here was computed at these settings (tyre, tread, speed, load): run them again at these ("Compute all samples") to compare.`
      : 'The only surface computed so far: load more (or "Compute all samples") to compare.', false);
    return;
  }
  const best = others.reduce((a, b) => (b.rrc_total < a.rrc_total ? b : a));
  const delta = r.rrc_total - best.rrc_total;
  setVerdict(delta >= 0
    ? `+${(delta * 1e3).toFixed(2)}e-3 over the lowest surface here at these settings (${best.name}): ${((delta / best.rrc_total) * 100).toFixed(1)} % more rolling resistance.`
    : `The lowest surface here: ${(-delta * 1e3).toFixed(2)}e-3 below the next (${best.name}), ${((-delta / best.rrc_total) * 100).toFixed(1)} % less rolling resistance.`, false);
}

/** The plots of a run, for clearing them when the run no longer holds. */
const RUN_PLOTS = ['plot-block', 'plot-node', 'plot-total', 'plot-map', 'plot-footprint', 'plot-energy', 'plot-node-power', 'plot-along'];

/**
 * No run result on screen: the table's values, the footprint, the energy,
 * the segments, the animation and the plots go, and the title says why.
 */
export function clearRrc(why) {
  for (const td of document.querySelectorAll('td[data-rrc]')) td.textContent = '—';
  document.querySelector('[data-footprint="columns"]').textContent = '—';
  document.querySelector('#footprint tbody').replaceChildren();
  $('footprint-file').hidden = true;
  for (const id of ['energy', 'along', 'anim-figure']) $(id).hidden = true;
  $('rrc-failure').hidden = true;
  $('rrc-source').textContent = `— ${why}`;
  for (const id of RUN_PLOTS) purge(id);
  lastResult = null;
}

/** The run's tyre and other settings in words, for its row of the comparison. */
export function describeRun(request) {
  const get = (path) => path.split('.').reduce((o, k) => o?.[k], request);
  const parts = [];
  for (const [id, f] of Object.entries(MODEL_FIELDS)) {
    if (id === 'speed' || id === 'load') continue;
    const p = TABLE[f.flag];
    const v = get(p.field);
    if (v === undefined || v === null) continue;
    if (p.default !== null && Math.abs(v - p.default) <= 1e-12 * Math.abs(p.default)) continue;
    parts.push(`${f.label} = ${sig(toPage(id, v), 3)}`);
  }
  if (request.unevenness_cutoff_mm === null) parts.push('unevenness kept');
  if (request.run?.flexible_road) parts.push('on the fitted flexible road');
  if (request.wheel_path_mm != null) parts.push(`wheel path at ${request.wheel_path_mm} mm`);
  const preset = $('tyre-preset');
  const belt = [...preset.options].find((o) => o.value === request.tyre?.tyre?.belt_edges)?.value ?? 'sidewalls';
  const tyre = request.tyre?.file ? `${tyreFileName} (ring)` : { sidewalls: 'plate on sidewalls', pinned: 'pinned plate', ring: 'ring' }[belt];
  return { tyre, settings: parts.join(', ') || 'defaults' };
}

let lastRun = null;

/** The result of the last simulation if it was a result (converged), else null. */
export function lastConvergedRun() {
  return lastRun;
}

/** Forgets the last run, so that a caller sees only the result of its own. */
export function forgetLastRun() {
  lastRun = null;
}

/** A run's result as its row of the comparison: a result, or not converged and why. */
export function recordResult(name, metrics, r, request, described = describeRun(request)) {
  recordRun({ name, metrics: comparableMetrics(metrics), result: r.failure ? null : r,
    failure: r.failure ? `not converged: ${inPageWords(r.failure)}` : undefined, request, described });
}

// The run the page is about: a reply for an older one is dropped.
let runToken = 0;
// The answer shown, and the run it is of.
let answered = null;

/** The shown answer again, against the comparison as it is now (a batch's rows came in after it). */
export function reanswer() {
  if (answered?.token === runToken) renderAnswer(...answered.args);
}

/** Stops a running simulation without a word: another surface takes its place. */
export function abandonRrc() {
  runToken++;
  job?.cancel();
}

/**
 * Runs the simulation of `bytes` with `request` in the worker, showing
 * progress; `precomputed`, the worker's reply of a run already made (a
 * batch's), is shown instead of running it again.
 */
export async function computeRrc(name, bytes, request, metrics, precomputed = null) {
  abandonRrc();
  const token = runToken;
  lastRun = null;
  const described = describeRun(request);
  const bar = $('rrc-progress');
  const status = $('rrc-status');
  const error = $('rrc-error');
  error.hidden = true;
  $('rrc-failure').hidden = true;
  // The table says a new run is on its way, not the last surface's numbers.
  for (const td of document.querySelectorAll('td[data-rrc]')) td.textContent = '…';
  $('rrc-source').textContent = `— ${name} (simulating…)`;
  document.body.dataset.rrcState = 'running';
  bar.value = 0;
  bar.hidden = false;
  $('rrc-cancel').hidden = false;
  status.textContent = `${name}: simulating…`;
  try {
    lap('rrc_sent_ms');
    const data = precomputed?.report ? precomputed : await job.run({ kind: 'rrc', bytes, request }, (p) => {
      bar.value = p.revolutions / p.max_revolutions;
      status.textContent = `${name}: ${p.phase.replace('_', ' ')}, revolution ${p.revolutions.toFixed(2)}…`;
    });
    lap('rrc_reply_ms');
    timings.rrc_core_ms = data.ms;
    if (token !== runToken) return false;
    const r = data.report.result;
    renderTable(r);
    const footprint = r.footprint;
    if (footprint) renderFootprint(footprint);
    lap('rrc_table_ms');
    await plotly();
    renderPlots(r);
    renderEnergy(r);
    showAnimation(r);
    renderAlong(r);
    if (data.report.wheel_path) plotHeightMap(data.report.wheel_path);
    if (footprint) plotFootprint(footprint);
    $('rrc-source').textContent = `— ${name}, ${r.speed_kmh} km/h, ${r.load_n} N`;
    status.textContent = r.failure
      ? `${name}: simulated in ${data.ms.toFixed(0)} ms, but the run did not converge.`
      : `${name}: simulated in ${data.ms.toFixed(0)} ms.`;
    // A batch's run is recorded by the batch, in its input order.
    if (!precomputed) recordResult(name, metrics, r, request, described);
    lastRun = r.failure ? null : r;
    answered = { token, args: [name, r, metrics, settingsKey(request)] };
    renderAnswer(...answered.args);
    lap('rrc_shown_ms');
    document.body.dataset.rrcState = 'done';
    return true;
  } catch (e) {
    if (token !== runToken) return false;
    clearRrc(e.message === 'cancelled' ? `${name}: cancelled` : `${name}: the simulation failed`);
    if (e.message === 'cancelled') {
      status.textContent = 'Simulation cancelled.';
      answerCancelled(name, comparableMetrics(metrics));
      document.body.dataset.rrcState = 'cancelled';
      return false;
    }
    const message = inPageWords(e.message);
    error.textContent = `${name}: ${message}`;
    error.hidden = false;
    status.textContent = 'The simulation failed.';
    answerFailed(name, `The simulation failed: ${message}`, { metrics: comparableMetrics(metrics) });
    recordRun({ name, metrics: comparableMetrics(metrics), result: null, failure: `failed: ${message}`, request, described });
    document.body.dataset.rrcState = 'error';
    return true;
  } finally {
    if (token === runToken) {
      bar.hidden = true;
      $('rrc-cancel').hidden = true;
    }
  }
}

/** The last result of a simulation (for the JSON export). */
export function lastRrcResult() {
  return lastResult;
}

/**
 * A new number of elements a block refines the grid of the same tread, as
 * `texroll rrc --elements-per-block` does (the core's TreadParams::refined):
 * the voids keep their length, and each element's stiffness and damping
 * scale with its length. The fields show the per-element values sent.
 */
function keepTreadOnRefine() {
  const blocks = $('block-elements');
  blocks.addEventListener('focus', () => {
    blocks.dataset.previous = blocks.value;
  });
  blocks.addEventListener('change', () => {
    const [from, to] = [parseDecimal(blocks.dataset.previous), parseDecimal(blocks.value)];
    blocks.dataset.previous = blocks.value;
    if (!field('block-elements').ok || !(from > 0) || from === to) return;
    const ratio = from / to;
    // Voids and stagger keep their length in mm (TreadParams::refined).
    for (const id of ['voids', 'stagger']) $(id).value = String(Math.round(parseDecimal($(id).value) / ratio));
    for (const id of ['tread-k', 'tread-d']) $(id).value = String(Number((parseDecimal($(id).value) * ratio).toPrecision(12)));
    for (const id of ['voids', 'stagger', 'tread-k', 'tread-d']) field(id);
  });
}

export function wireRrc() {
  job = new WorkerJob('simulation');
  wireAnimation();
  keepTreadOnRefine();
  $('map-instant').addEventListener('input', (e) => lastResult && renderForceMap(lastResult, Number(e.target.value)));
  $('rrc-cancel').addEventListener('click', cancelRrc);
  for (const id of Object.keys(RRC_LIMITS)) {
    $(id).addEventListener('input', () => {
      field(id);
      markReplaced();
    });
  }
  markReplaced();
}
