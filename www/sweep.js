// RRC against speed for the current surface (issue 6): one simulation per
// speed in its own worker, the tyre model rebuilt for each, with progress
// and cancel; a plot of RRC_texture and the power against speed.

import { WorkerJob } from './job.js';

const $ = (id) => document.getElementById(id);
export const SWEEP_SPEEDS_KMH = [20, 40, 60, 80, 100, 120];

let job = null;
let stopped = false;

function cancelSweep() {
  stopped = true;
  job.cancel();
}

export async function computeSweep(name, bytes, request) {
  stopped = false;
  const status = $('sweep-status');
  document.body.dataset.sweepState = 'running';
  $('sweep-cancel').hidden = false;
  const points = [];
  try {
    for (const [k, v] of SWEEP_SPEEDS_KMH.entries()) {
      if (stopped) throw new Error('cancelled');
      status.textContent = `${name}: ${v} km/h (${k + 1} of ${SWEEP_SPEEDS_KMH.length})…`;
      const req = structuredClone(request);
      req.tyre.operating_point.speed_kmh = v;
      const { report } = await job.run({ kind: 'rrc', bytes, request: req });
      points.push({ speed_kmh: v, rrc_texture: report.result.rrc_texture, power_w: report.result.power_w });
    }
    if (window.Plotly) {
      Plotly.react('plot-sweep', [
        { x: points.map((p) => p.speed_kmh), y: points.map((p) => p.rrc_texture), type: 'scatter', mode: 'lines+markers',
          name: 'RRC_texture', hovertemplate: '%{x} km/h<br>RRC_texture = %{y:.5f}<extra></extra>' },
        { x: points.map((p) => p.speed_kmh), y: points.map((p) => p.power_w), type: 'scatter', mode: 'lines+markers',
          name: 'power [W]', yaxis: 'y2', hovertemplate: '%{x} km/h<br>P = %{y:.1f} W<extra></extra>' },
      ], {
        title: { text: 'Texture rolling resistance against speed (tyre model rebuilt per speed)', font: { size: 15 } },
        margin: { l: 70, r: 70, t: 40, b: 50 },
        xaxis: { title: { text: 'speed [km/h]' } },
        yaxis: { title: { text: 'RRC_texture [–]' } },
        yaxis2: { title: { text: 'dissipated power [W]' }, overlaying: 'y', side: 'right' },
      }, { responsive: true, displaylogo: false });
    }
    $('plot-sweep').dataset.points = JSON.stringify(points);
    status.textContent = `${name}: ${points.length} speeds simulated.`;
    document.body.dataset.sweepState = 'done';
  } catch (e) {
    status.textContent = e.message === 'cancelled' ? 'Speed sweep cancelled.' : `${name}: ${e.message}`;
    document.body.dataset.sweepState = e.message === 'cancelled' ? 'cancelled' : 'error';
  } finally {
    $('sweep-cancel').hidden = true;
  }
}

export function wireSweep(currentSurface) {
  job = new WorkerJob('speed sweep');
  $('sweep-cancel').addEventListener('click', cancelSweep);
  $('sweep-run').addEventListener('click', () => {
    const s = currentSurface();
    if (s) computeSweep(s.name, s.bytes, s.request);
  });
}
