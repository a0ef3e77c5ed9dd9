// The calculator page: reads the inputs, sends the file to the worker,
// shows the metrics and plots. No texture computation happens here: every
// number comes from the Rust core (pkg/, WebAssembly).

import { react } from './plots.js';
import { abandonRrc, clearRrc, computeRrc, describeRun, recordResult, describeRrcFields, forgetLastRun, lastConvergedRun, readRrcRequest, reanswer, setupTyreFile, wireRrc } from './rrc.js';
import { answerCancelled, answerComputing, answerFailed, answerMetrics, answerRefused, showFileError } from './state.js';
import { inPageWords } from './words.js';
import { docLink, watchCitations } from './docs.js';
import { wireHelp, writeHelp } from './help.js';
import { rrcText } from './format.js';
import { comparisonRows, recordRun, wireCompare } from './compare.js';
import { lastSavings, wireSavings } from './savings.js';
import { lastRrcResult } from './rrc.js';
import { wireBands } from './bands.js';
import { wireSweep } from './sweep.js';
import { wireRoad } from './road.js';
import { wireCampaign } from './campaign.js';
import { wireTeach } from './teach.js';
import { wireLive } from './live.js';
import { WorkerJob, WorkerPool } from './job.js';
import { plotly } from './plotly.js';
import { surface_line, synth_category } from '../pkg/texroll.js';
import { loadCore } from './core.js';
import { lap, startTimings, timings } from './timing.js';
import { applyParams, collectParams, download, paramsFromUrl, paramsToUrl } from './params.js';
import { checkNumber, invalidFields } from './field.js';
import { wireDropZone } from './drop.js';
import { comparableMetrics, leaveSurface, onPathPicked, plotSurface, renderSurfaceMetrics } from './surface.js';

const $ = (id) => document.getElementById(id);

/** Documented limits of the inputs (README, "Limits"); the core checks them too. */
const LIMITS = {
  alpha: { min: 0.5, max: 100, label: 'Spike constant α' },
  kappa: { min: 1, max: 1e6, label: 'Curvature limit κ' },
  spacing: { min: 0.001, max: 100, label: 'Spacing', optional: true },
  'synth-seed': { min: 0, max: 4294967295, label: 'The seed' },
};
// The core on the page's own thread, only for synthesizing a category
// (a few ms); loaded on first use so that it does not delay the first view.
let wasmReady = null;
const MAX_FILE_BYTES = 64 * 1024 * 1024;

let current = null; // {name, bytes}
// The surface the page is about: a result that arrives for an older one is dropped.
let surfaceToken = 0;
// The metrics run in a worker of their own (the file copied, so it stays loaded).
const metricsJob = new WorkerJob('computation');

/** Reads and checks a numeric field; shows the problem next to it. */
function numberField(id) {
  return checkNumber(id, LIMITS[id]);
}

function readOptions() {
  const alpha = numberField('alpha');
  const kappa = numberField('kappa');
  const spacing = numberField('spacing');
  if (!alpha.ok || !kappa.ok || !spacing.ok) return null;
  return {
    read: {
      units: $('units').value || null,
      x_units: $('x-units').value || null,
      z_units: $('z-units').value || null,
      spacing_mm: spacing.value,
      trim_plates: $('trim-plates').checked,
    },
    texture: {
      mpd: { spike_alpha: alpha.value },
      envelope: $('envelope').checked ? { max_curvature_per_m: kappa.value } : null,
    },
    preview_points: 4000,
  };
}

const mib = (bytes) => (bytes / 2 ** 20).toFixed(1);

const fmt = (v, digits) => (v === null || v === undefined || !Number.isFinite(v) ? '—' : v.toFixed(digits));

function showError(message) {
  const el = $('error');
  el.textContent = message;
  el.hidden = !message;
}

function renderMetrics(name, r) {
  $('source-name').textContent = `— ${name}`;
  const set = (key, text) => {
    document.querySelector(`[data-metric="${key}"]`).textContent = text;
  };
  set('mpd_mm', fmt(r.mpd_mm, 3));
  set(
    'mpd_note',
    `${r.valid_segments} of ${r.total_segments} baselines valid` +
      (r.mpd_stdev_mm != null ? `, s = ${fmt(r.mpd_stdev_mm, 3)} mm` : '') +
      `, α = ${r.spike_alpha}`,
  );
  set('etd_mm', fmt(r.etd_mm, 3));
  set('rms_mm', fmt(r.rms_mm, 3));
  set('ra_mm', fmt(r.ra_mm, 3));
  set('rsk', fmt(r.rsk, 3));
  set('rku', fmt(r.rku, 3));
  set('lmi_db', fmt(r.lmi_db, 1));
  set('lma_db', fmt(r.lma_db, 1));
  set('lme_db', fmt(r.lme_db, 1));
  const rd = r.read;
  const unit = (u) => ({ mm: 'mm', m: 'm', um: 'µm' })[u];
  const parts = [
    `${rd.format} file, ${rd.delimiter} separated${rd.decimal_comma ? ', decimal commas' : ''}`,
    `x in ${unit(rd.x_units)} (${rd.x_units_source}), z in ${unit(rd.z_units)} (${rd.z_units_source})`,
    `${r.samples.toLocaleString('en')} samples at ${fmt(r.spacing_mm, 4)} mm over ${fmt(r.length_m, 3)} m`,
    `${r.interpolated_points.toLocaleString('en')} points interpolated (drop-outs and gaps)`,
  ];
  if (rd.plates_trimmed_mm) {
    parts.push(`reference plates cut: kept ${fmt(rd.plates_trimmed_mm[0], 1)}–${fmt(rd.plates_trimmed_mm[1], 1)} mm`);
  }
  if (r.enveloped) parts.push('profile enveloped');
  for (const note of r.notes ?? []) parts.push(inPageWords(note));
  $('read-summary').textContent = parts.join(' · ') + '.';
  adviseOnBaselines(r);
}

/**
 * When the spike criterion discards most MPD baselines, say so and offer the
 * constant captif-slp uses for chip seals (issue 30, defect 15): ISO 13473-1
 * §7.5 marks a sample as a spike where it jumps by α × the spacing or more,
 * and a baseline with too many spikes is not valid. Chip seals and surface
 * dressings have steep chip flanks that α = 3 takes for spikes.
 */
function adviseOnBaselines(r) {
  const advice = $('mpd-advice');
  const discarded = r.total_segments - r.valid_segments;
  advice.hidden = !(r.total_segments > 0 && discarded > r.total_segments / 2);
  if (advice.hidden) return;
  $('mpd-advice-text').innerHTML = `${discarded} of ${r.total_segments} MPD baselines were discarded by the spike criterion
    (α = ${r.spike_alpha}, ISO 13473-1 §7.5: a jump of α × the spacing or more between samples is a spike), so MPD and
    ETD have no value. Steep chip flanks read as spikes at α = 3: for chip seals and surface dressings
    <a href="https://github.com/captif-nz/captif-slp">captif-slp</a> uses α = 6 (docs/model.md, "MPD").`;
  $('mpd-alpha-6').hidden = r.spike_alpha >= 6;
}

const plotLayout = (title, xaxis, yaxis) => ({
  title: { text: title, font: { size: 15 } },
  margin: { l: 60, r: 15, t: 40, b: 50 },
  xaxis,
  yaxis,
  hovermode: 'closest',
});

function renderPlots(r) {
  if (!window.Plotly) return;
  const cfg = { responsive: true, displaylogo: false };
  if (r.areal) {
    plotSurface(r);
    return;
  }
  react(
    'plot-profile',
    [{ x: r.preview.x_m, y: r.preview.z_mm, type: 'scatter', mode: 'lines', line: { width: 1 }, name: 'profile',
       hovertemplate: 'x = %{x:.4f} m<br>z = %{y:.3f} mm<extra></extra>' }],
    plotLayout('Profile', { title: { text: 'distance x [m]' } }, { title: { text: 'height z [mm]' } }),
    cfg,
  );
  const s = r.spectrum;
  react(
    'plot-spectrum',
    [{ x: s.centre_wavelength_mm, y: s.level_db, type: 'scatter', mode: 'lines+markers', name: 'L_tx',
       hovertemplate: 'λ = %{x} mm<br>L = %{y:.1f} dB<extra></extra>' }],
    plotLayout(
      '1/3-octave texture spectrum (ISO 13473-4)',
      { title: { text: 'centre wavelength λ [mm]' }, type: 'log', autorange: 'reversed',
        tickvals: [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500] },
      { title: { text: 'L_tx [dB re 1 µm]' } },
    ),
    cfg,
  );
}

/** Every metric cell at `text` (… while computing, — when there is nothing). */
function clearMetrics(text) {
  for (const td of document.querySelectorAll('td[data-metric]')) td.textContent = td.dataset.metric === 'mpd_note' ? '' : text;
  $('read-summary').textContent = '';
  $('mpd-advice').hidden = true;
}

/** The surface `name` has no result: said at the top, its old numbers gone. */
function surfaceFailed(name, message, fileError = true) {
  abandonRrc();
  clearMetrics('—');
  $('source-name').textContent = `— ${name}: not read`;
  if (window.Plotly) for (const id of ['plot-profile', 'plot-spectrum']) window.Plotly.purge(id);
  clearRrc(fileError ? 'the file could not be read' : 'not computed');
  answerFailed(name, message, { fileError });
  showError(message);
  $('status').textContent = fileError ? `${name} could not be read.` : `${name} was not computed.`;
  document.body.dataset.state = 'error';
}

/** Metrics, then the rolling resistance in its own worker; resolves when the
 * simulation has ended (true) or was cancelled (false). `precomputed`: the
 * reply of the surface's run made in a batch, shown without running again. */
async function compute(precomputed = null) {
  if (!current) return false;
  const options = readOptions();
  const rrcRequest = options && readRrcRequest(options);
  if (!rrcRequest) {
    const fields = invalidFields($('inputs'));
    const message = `Not computed: ${fields.join(', ') || 'some parameters'} out of range; see the message${fields.length > 1 ? 's' : ''} beside ${fields.length > 1 ? 'them' : 'it'}.`;
    answerRefused(message);
    showError(message);
    return false;
  }
  showError('');
  paramsToUrl();
  startTimings();
  const { name, bytes } = current;
  const token = ++surfaceToken;
  answerComputing(name);
  clearMetrics('…');
  $('source-name').textContent = `— ${name} (computing…)`;
  $('status').textContent = `Computing ${name}…`;
  document.body.dataset.state = 'computing';
  $('compute').disabled = true;
  $('cancel').hidden = false;
  let simulation = Promise.resolve(false);
  try {
    const { report, ms, version, core } = await metricsJob.run({ bytes, options });
    lap('metrics_reply_ms');
    timings.metrics_core_ms = ms;
    if (token !== surfaceToken) return false;
    if (version) $('version').textContent = `${version} (${core === 'simd' ? 'WebAssembly with SIMD' : 'WebAssembly'})`;
    if (core) document.body.dataset.core = core;
    if (report.areal) renderSurfaceMetrics(name, report);
    else {
      leaveSurface();
      renderMetrics(name, report);
    }
    answerMetrics(comparableMetrics(report));
    lap('metrics_shown_ms');
    plotly().then(() => renderPlots(report));
    $('status').textContent = `${name}: computed in ${ms.toFixed(0)} ms.`;
    document.body.dataset.state = 'done';
    // The rolling resistance follows in its own worker; the metrics stay.
    // A run on a flexible road is its own row of the comparison.
    const rrcName = rrcRequest.run.flexible_road ? `${name} on the fitted flexible road` : name;
    simulation = computeRrc(rrcName, bytes, rrcRequest, report, precomputed);
  } catch (e) {
    if (token !== surfaceToken) return false;
    if (e.message === 'cancelled') {
      clearMetrics('—');
      clearRrc('cancelled');
      answerCancelled(name);
      $('status').textContent = 'Cancelled.';
      document.body.dataset.state = 'error';
    } else {
      surfaceFailed(name, `${name}: ${inPageWords(e.message)}`, true);
    }
  } finally {
    $('compute').disabled = false;
    $('cancel').hidden = true;
  }
  return simulation;
}

/**
 * The order a batch sends its surfaces to the pool in: the one the page
 * will show first, so that it is drawn while the others run, then the rest
 * largest first (longest processing time first: the last to start are the
 * short runs, so the workers end close together). Size in bytes stands for
 * a run's length.
 */
function batchOrder(surfaces, shown) {
  const rest = [...surfaces.keys()].filter((k) => k !== shown);
  rest.sort((a, b) => surfaces[b].bytes.length - surfaces[a].bytes.length || a - b);
  return [shown, ...rest];
}

/**
 * Many surfaces at the form's settings, into the comparison (issue 31):
 * their runs across the pool of workers, one per core, the rows in input
 * order; the last is shown on the page as a single run is, drawn as soon as
 * its run is in. Cancel (the simulation's) stops every worker.
 */
async function computeMany(surfaces, what, dropNote = '') {
  const options = readOptions();
  const request = options && readRrcRequest(options);
  if (!request) return compute();
  abandonRrc();
  // A surface the user picks while the batch runs is the page's from then on.
  let mine = ++surfaceToken;
  const runName = (name) => (request.run.flexible_road ? `${name} on the fitted flexible road` : name);
  answerComputing(`${surfaces.length} ${what}`);
  showFileError(dropNote);
  const bar = $('rrc-progress');
  const lanes = Math.min(batchPool.size, surfaces.length);
  let finished = 0;
  // The progress of the batch, and its state while the page is the batch's.
  const showRunning = () => {
    if (surfaceToken === mine) {
      document.body.dataset.rrcState = 'running';
      [bar.value, bar.hidden, $('rrc-cancel').hidden] = [finished / surfaces.length, false, false];
    }
    $('compare-progress').textContent = finished
      ? `${finished} of ${surfaces.length} ${what} computed (${lanes} worker${lanes > 1 ? 's' : ''})…`
      : `${surfaces.length} ${what} on ${lanes} worker${lanes > 1 ? 's' : ''}…`;
  };
  showRunning();
  const shown = surfaces.length - 1;
  let showing = null;
  // How the shown run ended (done, or error for one that did not converge).
  let shownState = 'done';
  let drawn = false;
  const described = describeRun(request);
  // Each run that ended, in input order, into the comparison.
  const record = (replies) => surfaces.forEach((s, k) => {
    const reply = replies[k];
    if (!reply) return;
    if (!reply.ok) {
      recordRun({ name: runName(s.name), metrics: null, result: null, failure: `failed: ${inPageWords(reply.error)}`, request, described });
      return;
    }
    recordResult(runName(s.name), reply.report.metrics, reply.report.result, request, described);
  });
  let replies;
  try {
    replies = await batchPool.map(surfaces.map((s) => ({ kind: 'rrc', bytes: s.bytes, request })), (k, reply, done) => {
      finished = done;
      if (k === shown && reply.ok && surfaceToken === mine) {
        current = surfaces[k];
        // Drawn on the page's thread while the workers go on; the batch's
        // progress and cancel come back when it is drawn, if runs are left.
        showing = compute(reply).then((onPage) => {
          // Not drawn (the form became invalid, the metrics were cancelled): the batch's state is not its.
          shownState = onPage ? document.body.dataset.rrcState : 'cancelled';
          drawn = onPage;
          if (finished < surfaces.length) showRunning();
        });
        mine = surfaceToken;
      }
      if (finished < surfaces.length) showRunning();
    }, { settle: true, order: batchOrder(surfaces, shown) });
  } catch (e) {
    await showing;
    // The runs that ended before the cancel are kept, the shown one too.
    const kept = (e.results ?? []).filter(Boolean).length;
    record(e.results ?? []);
    if (surfaceToken === mine) {
      bar.hidden = true;
      $('rrc-cancel').hidden = true;
      if (drawn) {
        reanswer();
        document.body.dataset.rrcState = shownState;
      } else {
        clearRrc('batch cancelled');
        answerCancelled(`${surfaces.length} ${what}`);
        document.body.dataset.rrcState = 'cancelled';
      }
    }
    const stopped = e.message === 'cancelled' ? 'Batch cancelled' : `The batch stopped: ${inPageWords(e.message)}`;
    $('compare-progress').textContent = kept ? `${stopped}; ${kept} of ${surfaces.length} ${what} computed, in the comparison.` : `${stopped}.`;
    return false;
  }
  record(replies);
  if (showing) {
    await showing;
    if (surfaceToken === mine) {
      [bar.hidden, $('rrc-cancel').hidden] = [true, true];
      document.body.dataset.rrcState = shownState;
    }
    reanswer();
  } else if (surfaceToken === mine) {
    // The last surface's run failed: shown as a single run's failure is.
    current = surfaces[shown];
    await compute(null);
  }
  if (surfaceToken !== mine) {
    $('compare-progress').textContent = `All ${what} computed; ${current?.name ?? 'the surface you picked'} stays on the page.`;
    return true;
  }
  showFileError(dropNote);
  $('compare-progress').textContent = `All ${what} computed.`;
  return true;
}

const SAMPLES = ['captif_chipseal_station1.dat', 'generated_random_macrotexture.txt', 'generated_sine_10mm.csv'];
const batchPool = new WorkerPool('batch');

/** Every bundled sample, into the comparison. */
async function computeAll() {
  $('compare-all').disabled = true;
  try {
    const surfaces = await Promise.all(SAMPLES.map(async (name) => ({ name, bytes: new Uint8Array(await (await fetch(`samples/${name}`)).arrayBuffer()) })));
    await computeMany(surfaces, 'samples');
  } finally {
    $('compare-all').disabled = false;
  }
}

async function loadFile(file) {
  if (file.size > MAX_FILE_BYTES) {
    surfaceToken++;
    surfaceFailed(file.name, `${file.name}: the file is ${mib(file.size)} MiB (${file.size.toLocaleString('en')} bytes); the limit is 64 MiB.`, true);
    return false;
  }
  current = { name: file.name, bytes: new Uint8Array(await file.arrayBuffer()) };
  return compute();
}

/** One file as the page computes it; several across the pool into the comparison. */
async function loadFiles(files) {
  const list = [...files];
  if (list.length === 1) return loadFile(list[0]);
  const tooLarge = list.filter((f) => f.size > MAX_FILE_BYTES);
  for (const f of tooLarge) {
    recordRun({ name: f.name, metrics: null, result: null, failure: `failed: the file is ${mib(f.size)} MiB; the limit is 64 MiB`, request: null, described: null });
  }
  // Said where the files were dropped, too, while the others run and after.
  const note = tooLarge.length
    ? `${tooLarge.map((f) => `${f.name} (${mib(f.size)} MiB)`).join(', ')}: over the 64 MiB limit, not computed.`
    : '';
  showFileError(note);
  const surfaces = await Promise.all(list.filter((f) => f.size <= MAX_FILE_BYTES)
    .map(async (f) => ({ name: f.name, bytes: new Uint8Array(await f.arrayBuffer()) })));
  if (surfaces.length) await computeMany(surfaces, 'files', note);
  return true;
}

async function loadSample(name) {
  const response = await fetch(`samples/${name}`);
  if (!response.ok) {
    surfaceFailed(name, `The sample ${name} could not be loaded (HTTP ${response.status}).`, true);
    return;
  }
  current = { name, bytes: new Uint8Array(await response.arrayBuffer()) };
  await compute();
}

/** The page's name of a synthesized category's profile. */
const categoryName = (category, seed) => `${category} seed ${seed} (synthesized)`;

/** A synthesized surface category, built by the core in this thread (a few ms). */
async function loadCategory(category) {
  const seed = numberField('synth-seed');
  if (!seed.ok) return;
  if (!Number.isInteger(seed.value)) {
    $('synth-seed-msg').textContent = 'The seed must be a whole number.';
    $('synth-seed').setAttribute('aria-invalid', 'true');
    return;
  }
  wasmReady ??= loadCore();
  await wasmReady;
  const text = synth_category(category, seed.value, 2.8, 0.2);
  current = { name: categoryName(category, seed.value), bytes: new TextEncoder().encode(text) };
  await compute();
}

/** The scan line under the wheel path's centre, run as a 2D profile into the comparison. */
async function runScanLine() {
  const y = Number(document.querySelector('#plot-profile').dataset.wheelPath);
  if (!current || !Number.isFinite(y)) return;
  const options = readOptions();
  if (!options) return;
  wasmReady ??= loadCore();
  await wasmReady;
  try {
    const text = surface_line(current.bytes, options, y);
    const base = current.name.replace(/ · line at y = .*$/, '');
    current = { name: `${base} · line at y = ${y.toFixed(1)} mm (2D)`, bytes: new TextEncoder().encode(text) };
    await compute();
    explainLineAgainstArea(base, current.name);
  } catch (e) {
    surfaceFailed(current.name, `${current.name}: ${inPageWords(e.message ?? String(e))}`, false);
  }
}

/**
 * The 2D run of a scan's centre line beside the scan's 3D run, at the same
 * settings, with why they differ (issue 30, defect 17; docs/validation.md,
 * "2D against 3D"). Shown under the scan's plot, where the button was.
 */
function explainLineAgainstArea(areaName, lineName) {
  const note = $('scan-note');
  const rows = comparisonRows();
  const line = rows.find((r) => r.name === lineName && Number.isFinite(r.rrc_texture));
  const area = line && rows.find((r) => r.name === areaName && r.settings_key === line.settings_key && Number.isFinite(r.rrc_texture));
  note.hidden = !(line && area);
  if (note.hidden) return;
  const ratio = line.rrc_texture / area.rrc_texture;
  note.innerHTML = `RRC texture: ${rrcText(area.rrc_texture)} in 3D, ${rrcText(line.rrc_texture)} for the centre line in 2D
    (${ratio.toFixed(1)}×). The 2D run lays one line under every tread column at once, so all columns meet the same
    stones in phase and the belt takes their forces together; in 3D each column rolls on its own strip of the scan and
    meets its own stones. On synthesized areas 3D gave 2-11 % of 2D
    (<a href="${docLink('validation.md', '2d-against-3d-issue-13-scriptsvalidationsh-threed')}">docs/validation.md, "2D against 3D"</a>).`;
}

function wire() {
  $('scan-line-2d').addEventListener('click', runScanLine);
  $('mpd-alpha-6').addEventListener('click', () => {
    $('alpha').value = '6';
    compute();
  });
  onPathPicked((y) => {
    $('wheel-path').value = y.toFixed(1);
    compute();
  });
  $('file').addEventListener('change', (e) => e.target.files.length && loadFiles(e.target.files));
  const drop = $('drop');
  wireDropZone(drop, loadFiles);
  drop.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault();
      $('file').click();
    }
  });
  for (const b of document.querySelectorAll('[data-category]')) {
    b.addEventListener('click', () => loadCategory(b.dataset.category));
  }
  for (const b of document.querySelectorAll('[data-sample]')) {
    b.addEventListener('click', () => loadSample(b.dataset.sample));
  }
  $('compute').addEventListener('click', () => compute());
  $('compare-all').addEventListener('click', computeAll);
  $('save-params').addEventListener('click', () =>
    download('texroll-parameters.json', JSON.stringify(collectParams(), null, 2) + '\n', 'application/json'));
  $('load-params').addEventListener('change', async (e) => {
    const file = e.target.files[0];
    if (!file) return;
    try {
      applyParams(JSON.parse(await file.text()));
      showError('');
      await compute();
    } catch (err) {
      showError(`${file.name}: ${err.message}`);
    }
  });
  $('export-json').addEventListener('click', () =>
    download('texroll-results.json', JSON.stringify({
      parameters: collectParams(),
      comparison: comparisonRows(),
      last_run: lastRrcResult(),
      savings: lastSavings(),
    }) + '\n', 'application/json'));
  $('rrc-cancel').addEventListener('click', () => {
    batchPool.cancel();
  });
  $('cancel').addEventListener('click', () => metricsJob.cancel());
  for (const id of ['alpha', 'kappa', 'spacing']) $(id).addEventListener('input', () => numberField(id));
}

wire();
describeRrcFields();
writeHelp();
wireHelp();
// Citations in the page's text, its own and what it writes, are links to the served documents.
watchCitations(document.body);
setupTyreFile();
try {
  paramsFromUrl();
} catch (e) {
  showError(`URL: ${e.message}`);
}
wireRrc();
wireCompare();
wireSavings(paramsToUrl);
const currentSurface = () => {
  const options = readOptions();
  const request = options && readRrcRequest(options);
  return current && request ? { name: current.name, bytes: current.bytes, request } : null;
};
wireBands(currentSurface);
wireSweep(currentSurface);
// The road fit's band is taken at the form's speed and load.
wireRoad(() => {
  const options = readOptions();
  return (options && readRrcRequest(options)?.tyre) ?? {};
});
// A campaign's model runs take the form's tyre and run parameters.
wireCampaign(() => {
  const options = readOptions();
  return (options && readRrcRequest(options)) ?? undefined;
});
wireLive();
// The guided demonstration drives the page as a user would.
wireTeach({
  saveParams: () => ({ params: collectParams(), road: $('road-use').checked }),
  restoreParams: ({ params, road }, ran) => {
    applyParams(params);
    $('road-use').checked = road;
    paramsToUrl();
    if (!ran) return;
    // What the page shows is still the step's run, at the step's settings.
    const note = $('answer-note');
    note.textContent = 'Shown: the demonstration\'s last run, at its own settings. Your settings are back in the form; Compute runs them.';
    note.hidden = false;
  },
  setDefaults: (p) => {
    // Every field at the value the page was written with, then the step's.
    for (const el of document.querySelectorAll('.inputs input, .inputs select')) {
      if (el.type === 'checkbox') el.checked = el.defaultChecked;
      else if (el.tagName === 'SELECT') el.value = [...el.options].find((o) => o.defaultSelected)?.value ?? el.options[0]?.value;
      else if (el.type !== 'file') el.value = el.defaultValue;
    }
    $('road-use').checked = false;
    applyParams(p);
  },
  load: async (name, bytes) => {
    forgetLastRun();
    current = { name, bytes };
    await compute();
    return lastConvergedRun();
  },
  categoryName: (category) => categoryName(category, 1),
  sampleBytes: async (name) => new Uint8Array(await (await fetch(`samples/${name}`)).arrayBuffer()),
  categoryBytes: async (category) => {
    wasmReady ??= loadCore();
    await wasmReady;
    return new TextEncoder().encode(synth_category(category, 1, 2.8, 0.2));
  },
});
$('road-run').addEventListener('click', () => {
  $('road-use').checked = true;
  compute();
});
loadSample('captif_chipseal_station1.dat');
