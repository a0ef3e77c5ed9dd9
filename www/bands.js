// Band sensitivity of the current surface (issue 6): every 1/3-octave band
// from 2 to 160 mm removed, alone and ±gain dB, in its own worker with
// progress and cancel; a bar chart of dRRC/dB with its noise, and the three
// texture ranges. The numbers come from the core (`band_study`).

const $ = (id) => document.getElementById(id);

let worker = null;
let pending = null;
let nextId = 1;

function startWorker() {
  worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  worker.onmessage = ({ data }) => {
    if (!pending || data.id !== pending.id) return;
    if (data.progress) return pending.onProgress(data.progress);
    const p = pending;
    pending = null;
    data.ok ? p.resolve(data) : p.reject(new Error(data.error));
  };
  worker.onerror = (e) => {
    if (pending) pending.reject(new Error(`the study stopped: ${e.message ?? 'worker error'}`));
    pending = null;
    worker.terminate();
    startWorker();
  };
}

function cancelBands() {
  if (!pending) return;
  pending.reject(new Error('cancelled'));
  pending = null;
  worker.terminate();
  startWorker();
}

function render(study) {
  const b = study.bands;
  if (window.Plotly) {
    Plotly.react(
      'plot-bands',
      [{
        x: b.map((r) => String(r.centre_wavelength_mm)),
        y: b.map((r) => r.d_rrc_per_db),
        error_y: { type: 'data', array: b.map((r) => r.d_rrc_per_db_noise), visible: true },
        type: 'bar',
        name: 'dRRC/dB',
        hovertemplate: '%{x} mm band<br>dRRC/dB = %{y:.3e}<extra></extra>',
      }],
      {
        title: { text: `Sensitivity of RRC_texture to each band (±${study.gain_db} dB)`, font: { size: 15 } },
        margin: { l: 70, r: 15, t: 40, b: 50 },
        xaxis: { title: { text: 'band centre wavelength [mm]' }, type: 'category' },
        yaxis: { title: { text: 'dRRC_texture per dB' } },
      },
      { responsive: true, displaylogo: false },
    );
  }
  const body = $('bands-groups');
  body.innerHTML = '';
  for (const g of study.groups) {
    const tr = document.createElement('tr');
    tr.innerHTML = `<th scope="row">${g.range}</th><td data-range="${g.range}-removed">${g.rrc_texture_removed.toFixed(5)}</td>` +
      `<td data-range="${g.range}-alone">${g.rrc_texture_alone.toFixed(5)}</td>`;
    body.append(tr);
  }
}

/** Runs the study of `bytes` with `request` (the RRC's) in the worker. */
export async function computeBands(name, bytes, request) {
  cancelBands();
  const status = $('bands-status');
  const bar = $('bands-progress');
  document.body.dataset.bandsState = 'running';
  bar.hidden = false;
  bar.value = 0;
  $('bands-cancel').hidden = false;
  try {
    const data = await new Promise((resolve, reject) => {
      const id = nextId++;
      pending = {
        id,
        resolve,
        reject,
        onProgress: (p) => {
          bar.value = p.run / p.runs;
          status.textContent = `${name}: run ${p.run} of ${p.runs}…`;
        },
      };
      const copy = bytes.slice().buffer;
      worker.postMessage({ id, kind: 'bands', bytes: copy, request, gain_db: 3 }, [copy]);
    });
    render(data.report);
    status.textContent = `${name}: ${data.report.runs} runs in ${(data.ms / 1000).toFixed(1)} s; base RRC_texture ${data.report.rrc_texture.toFixed(5)}.`;
    document.body.dataset.bandsState = 'done';
  } catch (e) {
    status.textContent = e.message === 'cancelled' ? 'Band study cancelled.' : `${name}: ${e.message}`;
    document.body.dataset.bandsState = e.message === 'cancelled' ? 'cancelled' : 'error';
  } finally {
    bar.hidden = true;
    $('bands-cancel').hidden = true;
  }
}

export function wireBands(currentSurface) {
  startWorker();
  $('bands-cancel').addEventListener('click', cancelBands);
  $('bands-run').addEventListener('click', () => {
    const s = currentSurface();
    if (s) computeBands(s.name, s.bytes, s.request);
  });
}
