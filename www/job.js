// One computation at a time in its own Web Worker (worker.js), with progress
// messages and cancel. Cancel terminates the worker, so a long simulation
// stops at once, and a fresh worker takes the next job. The worker starts
// with its first job: each compiles the core, and the page's first view
// should not wait for workers it does not use yet.

export class WorkerJob {
  /** `what` names the computation in the message of a crashed worker. */
  constructor(what) {
    this.what = what;
    this.pending = null;
    this.nextId = 1;
    this.worker = null;
  }

  start() {
    // The page's choice of the core's build goes with the worker (www/core.js).
    const core = globalThis.TEXROLL_CORE === 'scalar' ? '?core=scalar' : '';
    this.worker = new Worker(new URL(`./worker.js${core}`, import.meta.url), { type: 'module' });
    this.worker.onmessage = ({ data }) => {
      const p = this.pending;
      if (!p || data.id !== p.id) return;
      if (data.progress) return p.onProgress?.(data.progress);
      this.pending = null;
      data.ok ? p.resolve(data) : p.reject(new Error(data.error));
    };
    this.worker.onerror = (e) => {
      this.pending?.reject(new Error(`the ${this.what} stopped: ${e.message ?? 'worker error'}`));
      this.pending = null;
      this.stop();
    };
  }

  /** Posts `message` (its `bytes`, if any, copied and transferred); resolves with the reply. */
  run(message, onProgress) {
    return new Promise((resolve, reject) => {
      const id = this.nextId++;
      // A job still waiting is superseded: its caller hears so, never hangs.
      this.pending?.reject(new Error('cancelled'));
      this.pending = { id, resolve, reject, onProgress };
      if (!this.worker) this.start();
      if (message.bytes) {
        const copy = message.bytes.slice().buffer;
        this.worker.postMessage({ ...message, id, bytes: copy }, [copy]);
      } else {
        this.worker.postMessage({ ...message, id });
      }
    });
  }

  /** Stops the running job (its promise rejects with `cancelled`). */
  cancel() {
    if (!this.pending) return;
    this.pending.reject(new Error('cancelled'));
    this.pending = null;
    this.stop();
  }

  /** Ends the worker; the next job starts a fresh one. */
  stop() {
    this.worker?.terminate();
    this.worker = null;
  }
}

/**
 * How many workers a pool gets: one per core the browser reports, capped by
 * memory (a worker holds the core, a surface and its tyre model: about
 * 256 MB at the largest documented inputs, so four per GB of the
 * device's memory) and at 8. `globalThis.TEXROLL_WORKERS` overrides it, for
 * the benchmark that measures one worker against the pool.
 */
export function poolSize() {
  const forced = Number(globalThis.TEXROLL_WORKERS);
  if (Number.isInteger(forced) && forced >= 1) return forced;
  const cores = navigator.hardwareConcurrency || 2;
  const memoryGb = navigator.deviceMemory ?? 4;
  return Math.max(1, Math.min(cores, 8, Math.floor(memoryGb * 4)));
}

/**
 * Independent computations across a pool of workers (issue 31): results
 * in input order, progress counted across the pool, and cancel stops every
 * worker. A failure stops the rest and rejects with it.
 */
export class WorkerPool {
  constructor(what, size = poolSize()) {
    this.what = what;
    this.size = size;
    this.jobs = [];
  }

  /**
   * Runs each of `messages`; `onResult(k, reply, done)` as each ends. With
   * `settle`, a run's own error is its reply ({ok: false, error}) and the
   * others go on; a cancel always stops them all. `onProgress(k, p)` gets
   * run k's progress messages. `order` (indices of `messages`) is the order
   * they are sent in; the results stay in input order.
   */
  async map(messages, onResult, { settle = false, onProgress = null, order = [...messages.keys()] } = {}) {
    const lanes = Math.min(this.size, messages.length);
    while (this.jobs.length < lanes) this.jobs.push(new WorkerJob(`${this.what} (worker ${this.jobs.length + 1})`));
    const results = new Array(messages.length);
    let next = 0;
    let done = 0;
    let failed = null;
    const lane = async (job) => {
      while (next < order.length && !failed) {
        const k = order[next++];
        try {
          results[k] = await job.run(messages[k], onProgress && ((p) => onProgress(k, p)));
        } catch (e) {
          if (!settle || e.message === 'cancelled') {
            failed ??= e;
            break;
          }
          results[k] = { ok: false, error: e.message };
        }
        done++;
        onResult?.(k, results[k], done);
      }
    };
    await Promise.all(this.jobs.slice(0, lanes).map(lane));
    if (failed) {
      this.cancel();
      // The runs that ended before it, for the caller to keep (undefined: not run).
      failed.results = results;
      throw failed;
    }
    return results;
  }

  /** Stops every worker of the pool (their runs reject with `cancelled`). */
  cancel() {
    for (const job of this.jobs) job.cancel();
  }
}
