// The patch in motion (issue 16): play, pause and scrub through one tread
// block's passage through the patch, frame by frame (consecutive steps
// where the frames asked fit: the core's `histories.clip`). Each frame is
// the contact-force map of the patch with the block outlined, and along the
// block's column the road, the tread tip and the belt. Drawn on a canvas,
// so that the browser's MediaRecorder can save it as a WebM video. Nothing
// is computed here but the drawing.

const $ = (id) => document.getElementById(id);

let run = null;
let frame = 0;
let playing = false;
let last = 0;
let clock = 0;
/** The largest node force and the centre line's height range over the whole window, for fixed scales. */
let scale = null;
/** The MediaRecorder of an export under way. */
let recorder = null;

/** Viridis-like colour for t in [0, 1] (five stops of matplotlib's viridis). */
function colour(t) {
  const stops = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
  const x = Math.min(Math.max(t, 0), 1) * (stops.length - 1);
  const i = Math.min(Math.floor(x), stops.length - 2);
  const f = x - i;
  const c = stops[i].map((v, k) => Math.round(v + f * (stops[i + 1][k] - v)));
  return `rgb(${c[0]}, ${c[1]}, ${c[2]})`;
}

function draw(k) {
  const r = run;
  const h = r.histories;
  const c0 = h.clip;
  const canvas = $('anim-canvas');
  const g = canvas.getContext('2d');
  const [rows, cols] = [r.contact_rows, r.contact_columns];
  const W = canvas.width;
  const H = canvas.height;
  g.fillStyle = '#fff';
  g.fillRect(0, 0, W, H);
  const left = 60;
  const cell = (W - left - 20) / rows;
  const mapTop = 30;
  const rowH = 18;
  const map = c0.force_maps_n[k];
  const fmax = scale.fmax;
  for (let c = 0; c < cols; c++) {
    for (let row = 0; row < rows; row++) {
      const f = map[row * cols + c];
      g.fillStyle = f > 0 ? colour(f / fmax) : '#f1f1f1';
      g.fillRect(left + row * cell, mapTop + c * rowH, Math.ceil(cell), rowH - 1);
    }
  }
  // The travelling block: its rows in its column, where they are inside the patch.
  const [first, last] = c0.block_rows[k];
  const [b0, b1] = [Math.max(first, 0), Math.min(last, rows - 1)];
  if (b0 <= b1) {
    g.strokeStyle = '#d62728';
    g.lineWidth = 2;
    g.strokeRect(left + b0 * cell, mapTop + c0.column * rowH - 1, (b1 - b0 + 1) * cell, rowH + 1);
  }
  g.fillStyle = '#1a1a1a';
  g.font = '13px system-ui, sans-serif';
  const t = (c0.time_s[k] - h.measured_time_s[0]) * 1e3;
  const total = map.reduce((a, b) => a + b, 0);
  const n = c0.force_maps_n.length;
  g.fillText(`t = ${t.toFixed(2)} ms into the measured window · frame ${k + 1} of ${n} · ΣF = ${total.toFixed(0)} N · block (red) ${c0.block_force_n[k].toFixed(1)} N`, left, 18);
  g.fillText('columns', 4, mapTop + cols * rowH / 2);
  // The centre line, heights in mm relative to the lowest drawn.
  const lineTop = mapTop + cols * rowH + 30;
  const lineH = H - lineTop - 30;
  const series = [c0.centre_road_m[k], c0.centre_tip_m[k], c0.centre_belt_m[k]];
  const [lo, hi] = [scale.lo, scale.hi];
  const y = (v) => lineTop + lineH - ((v - lo) / Math.max(hi - lo, 1e-9)) * lineH;
  const xAt = (row) => left + (row + 0.5) * cell;
  if (b0 <= b1) {
    g.fillStyle = '#fbe3e3';
    g.fillRect(left + b0 * cell, lineTop, (b1 - b0 + 1) * cell, lineH);
  }
  g.fillStyle = '#d9d9d9';
  g.beginPath();
  g.moveTo(xAt(0), lineTop + lineH);
  series[0].forEach((v, row) => g.lineTo(xAt(row), y(v)));
  g.lineTo(xAt(rows - 1), lineTop + lineH);
  g.closePath();
  g.fill();
  for (const [v, stroke, name, dy] of [[series[1], '#1f77b4', 'tread tip x₁', 0], [series[2], '#d95f02', 'tip without compression (s + x₂)', 16]]) {
    g.strokeStyle = stroke;
    g.lineWidth = 2;
    g.beginPath();
    v.forEach((z, row) => (row ? g.lineTo(xAt(row), y(z)) : g.moveTo(xAt(row), y(z))));
    g.stroke();
    g.fillStyle = stroke;
    g.fillText(name, W - 230, lineTop + 14 + dy);
  }
  g.fillStyle = '#595959';
  g.fillText('road (grey)', W - 230, lineTop + 46);
  g.fillStyle = '#1a1a1a';
  g.fillText(`${((hi - lo) * 1e3).toFixed(2)} mm`, 4, lineTop + 12);
  g.fillText(`leading edge ←   rows   → trailing edge · lines along column ${c0.column + 1}, the block's`, left, H - 8);
  const where = b0 <= b1 ? `the block in rows ${b0 + 1}-${b1 + 1} of ${rows}, carrying ${c0.block_force_n[k].toFixed(1)} N` : 'the block outside the patch';
  canvas.setAttribute('aria-label', `The patch in motion, frame ${k + 1} of ${n}: t = ${t.toFixed(2)} ms, total contact force ${total.toFixed(0)} N, ${where}`);
  canvas.dataset.frame = String(k);
  canvas.dataset.frameTime = String(c0.time_s[k]);
  canvas.dataset.frameForce = String(total);
  canvas.dataset.blockRows = `${first},${last}`;
  $('anim-frame').value = String(k);
  $('anim-label').textContent = `frame ${k + 1} / ${n}`;
}

/** Seconds of real time per frame at the chosen speed (1×: a revolution in 10 s). */
function secondsPerFrame() {
  const c = run.histories.clip;
  const n = c.time_s.length;
  const span = n > 1 ? (c.time_s[n - 1] - c.time_s[0]) / (n - 1) : 0;
  const revolution = run.revolutions > 0 ? run.time_step_s * run.measured_steps / run.measured_revolutions : 1;
  return (span / revolution) * 10 / Number($('anim-speed').value);
}

function tick(now) {
  if (!playing) return;
  clock += (now - last) / 1000;
  last = now;
  const per = secondsPerFrame();
  if (clock >= per) {
    const n = run.histories.clip.force_maps_n.length;
    const steps = Math.floor(clock / per);
    clock -= steps * per;
    const next = frame + steps;
    frame = next % n;
    draw(frame);
    if (onWrap && next >= n) onWrap();
  }
  requestAnimationFrame(tick);
}

let onWrap = null;

/** Ends an export under way, saving what it recorded (`discard`: dropping it). */
function endExport(discard) {
  if (!recorder) return;
  const r = recorder;
  recorder = null;
  onWrap = null;
  r.discard = discard;
  r.stop();
}

function play(on) {
  if (!on) endExport(true);
  playing = on;
  $('anim-play').textContent = on ? 'Pause' : 'Play';
  if (on) {
    last = performance.now();
    clock = 0;
    requestAnimationFrame(tick);
  }
}

/** Plays the window once from the first frame and saves it as WebM. */
function exportVideo() {
  const canvas = $('anim-canvas');
  if (!canvas.captureStream || !window.MediaRecorder || !MediaRecorder.isTypeSupported('video/webm')) {
    $('anim-label').textContent = 'this browser cannot record WebM video (MediaRecorder)';
    return;
  }
  play(false);
  const r = new MediaRecorder(canvas.captureStream(30), { mimeType: 'video/webm' });
  const chunks = [];
  r.ondataavailable = (e) => e.data.size && chunks.push(e.data);
  r.onstop = () => {
    $('anim-export').disabled = false;
    $('anim-frame').disabled = false;
    if (r.discard) return;
    const blob = new Blob(chunks, { type: 'video/webm' });
    canvas.dataset.exportBytes = String(blob.size);
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = 'texroll-patch.webm';
    a.click();
    URL.revokeObjectURL(a.href);
  };
  $('anim-export').disabled = true;
  $('anim-frame').disabled = true;
  frame = 0;
  draw(0);
  r.start();
  playing = true;
  $('anim-play').textContent = 'Pause';
  last = performance.now();
  clock = 0;
  recorder = r;
  // One pass of the window, then the file.
  onWrap = () => {
    playing = false;
    $('anim-play').textContent = 'Play';
    endExport(false);
  };
  requestAnimationFrame(tick);
}

/** Shows the animation of a run's snapshots (none for a failed run). */
export function showAnimation(r) {
  const figure = $('anim-figure');
  const c = r.histories.clip;
  const usable = !r.failure && c?.force_maps_n?.length > 1;
  figure.hidden = !usable;
  play(false);
  if (!usable) return;
  run = r;
  frame = 0;
  const heights = [...c.centre_road_m, ...c.centre_tip_m, ...c.centre_belt_m];
  let [fmax, lo, hi] = [1e-12, Infinity, -Infinity];
  for (const m of c.force_maps_n) for (const f of m) fmax = Math.max(fmax, f);
  for (const line of heights) for (const z of line) [lo, hi] = [Math.min(lo, z), Math.max(hi, z)];
  scale = { fmax, lo, hi };
  $('anim-frame').max = String(c.force_maps_n.length - 1);
  draw(0);
}

export function wireAnimation() {
  $('anim-play').addEventListener('click', () => run && play(!playing));
  $('anim-frame').addEventListener('input', (e) => {
    if (!run) return;
    play(false);
    frame = Number(e.target.value);
    draw(frame);
  });
  $('anim-export').addEventListener('click', () => run && exportVideo());
}
