// The analysis runs here, off the page's thread, so that a large file never
// freezes the page. Messages: {id, bytes, options} in; {id, ok, report |
// error} out. The page terminates the worker to cancel.

import init, { analyse, version } from '../pkg/texroll.js';

const ready = init();

self.onmessage = async ({ data }) => {
  const { id, bytes, options } = data;
  try {
    await ready;
    const started = performance.now();
    const report = analyse(new Uint8Array(bytes), options);
    self.postMessage({ id, ok: true, report, ms: performance.now() - started, version: version() });
  } catch (e) {
    self.postMessage({ id, ok: false, error: typeof e === 'string' ? e : (e?.message ?? String(e)) });
  }
};
