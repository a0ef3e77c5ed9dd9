// The run parameters as a shareable set: read from and written to the form,
// the URL (?speed_kmh=60&…) and a JSON file that can be loaded back.

import { PARAMETERS } from './parameters.js';

const $ = (id) => document.getElementById(id);

/** Form field of each parameter, and how to read it. */
const FIELDS = {
  units: ['units', 'select'],
  x_units: ['x-units', 'select'],
  z_units: ['z-units', 'select'],
  spacing_mm: ['spacing', 'number'],
  trim_plates: ['trim-plates', 'check'],
  spike_alpha: ['alpha', 'number'],
  envelope: ['envelope', 'check'],
  envelope_curvature_per_m: ['kappa', 'number'],
  speed_kmh: ['speed', 'number'],
  load_n: ['load', 'number'],
  inflation_kpa: ['inflation', 'number'],
  belt_alpha_per_s: ['belt-alpha', 'number'],
  belt_edges: ['tyre-preset', 'select'],
  belt_damping_ratio: ['belt-zeta', 'number'],
  block_length_mm: ['block-length', 'number'],
  elements_per_block: ['block-elements', 'number'],
  block_width_mm: ['block-width', 'number'],
  block_height_mm: ['block-height', 'number'],
  void_elements: ['voids', 'number'],
  column_stagger_elements: ['stagger', 'number'],
  rib_columns: ['ribs', 'number'],
  tread_stiffness_n_per_m: ['tread-k', 'number'],
  tread_damping_ns_per_m: ['tread-d', 'number'],
  tread_loss_factor: ['tread-eta', 'number'],
  indentation_loss_factor: ['indent-eta', 'number'],
  shear_modulus_mpa: ['tread-g', 'number'],
  rrc_smooth: ['rrc-smooth', 'number'],
  nt: ['nt', 'number'],
  unevenness: ['unevenness', 'check'],
  unevenness_cutoff_mm: ['unevenness-cutoff', 'number'],
  max_revolutions: ['revolutions', 'number'],
  measured_windows: ['windows', 'number'],
  load_tolerance_percent: ['load-tolerance', 'number'],
  segment_length_m: ['segment-length', 'number'],
  wheel_path_mm: ['wheel-path', 'number'],
  // What it saves (www/savings.js): the reference by its surface's name.
  savings_reference: ['savings-reference', 'named'],
  aadt: ['savings-aadt', 'number'],
  car_share_percent: ['savings-cars', 'number'],
  length_km: ['savings-length', 'number'],
  years: ['savings-years', 'number'],
  fuel: ['savings-fuel', 'select'],
  fuel_l_per_100km: ['savings-consumption', 'number'],
  co2_kg_per_l: ['savings-co2', 'number'],
  fuel_price_per_l: ['savings-price', 'number'],
  calibration_intercept: ['savings-cal-a', 'number'],
  calibration_slope: ['savings-cal-b', 'number'],
  calibration_slope_low: ['savings-cal-b-low', 'number'],
  calibration_slope_high: ['savings-cal-b-high', 'number'],
  // The tyre's construction, by its flags' keywords (www/rrc.js makes its fields from the table).
  ...Object.fromEntries(PARAMETERS.filter((p) => p.group === 'tyre').map((p) => [p.flag.replaceAll('-', '_'), [`tyre-${p.flag}`, 'number']])),
};

export function collectParams() {
  const out = { format: 'texroll-parameters-1' };
  for (const [key, [id, kind]] of Object.entries(FIELDS)) {
    const el = $(id);
    out[key] = kind === 'check' ? el.checked
      : kind === 'named' ? (el.selectedOptions[0]?.dataset.name ?? el.dataset.wanted ?? '')
      : el.value;
  }
  return out;
}

/** Sets the form from a parameter set; unknown keys are named in the error. */
export function applyParams(p) {
  const unknown = Object.keys(p).filter((k) => k !== 'format' && !(k in FIELDS));
  if (unknown.length) throw new Error(`unknown parameter${unknown.length > 1 ? 's' : ''}: ${unknown.join(', ')}`);
  for (const [key, value] of Object.entries(p)) {
    if (key === 'format') continue;
    const [id, kind] = FIELDS[key];
    const el = $(id);
    if (kind === 'check') el.checked = value === true || value === 'true';
    // A choice among rows still to come: kept until they are there.
    else if (kind === 'named') el.dataset.wanted = String(value);
    else el.value = String(value);
    el.dispatchEvent(new Event('input'));
  }
}

export function paramsFromUrl() {
  const q = new URLSearchParams(location.search);
  if ([...q.keys()].length === 0) return;
  applyParams(Object.fromEntries(q.entries()));
}

export function paramsToUrl() {
  const p = collectParams();
  delete p.format;
  // The section in view (#…) stays in the URL beside the parameters.
  history.replaceState(null, '', `?${new URLSearchParams(Object.entries(p).map(([k, v]) => [k, String(v)]))}${location.hash}`);
}

export function download(name, text, type) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  a.click();
  URL.revokeObjectURL(a.href);
}
