// Browser benchmark of the page's worker pool (issue 31; not a test: it
// prints figures for docs/performance.md). The page's speed sweep of the
// bundled chip seal (six runs, each its own tyre model) and "Compute all
// samples" (three surfaces) are timed with one worker and with the pool
// (one worker per core), alternated in one headless Chromium so that both
// meet the same machine load.
//
//   node scripts/bench-pool.mjs [rounds] [case] [--against DIR]
//   (after scripts/setup.sh; case: a part of a case's name, e.g. band;
//   DIR: a worktree of another commit, e.g. `git worktree add /tmp/prev
//   HEAD~1` with pkg/ and node_modules/ linked in, whose page is timed in
//   the same alternation, so that two commits meet the same machine load)

import { resolve } from 'node:path';
import { cpus } from 'node:os';
import { startSite } from './site.mjs';

const args = process.argv.slice(2);
const at = args.indexOf('--against');
const against = at >= 0 ? resolve(args.splice(at, 2)[1]) : null;
const rounds = Number(args[0] ?? 3);
// Only the cases whose name holds this (e.g. "band"), if given.
const only = args[1] ?? '';
const site = await startSite();
const sites = [['this commit', site]];
if (against) sites.push([against, await (await import(`${against}/scripts/site.mjs`)).startSite()]);

/**
 * Seconds from the click on `button` until `done()` holds in the page of
 * `at` (a started site), with `workers` workers (null: the pool's own size).
 */
async function seconds(at, workers, button, done, setup = '') {
  const { base, browser } = at;
  const page = await browser.newPage();
  if (workers) await page.addInitScript((n) => { globalThis.TEXROLL_WORKERS = n; }, workers);
  await page.goto(`${base}/`);
  await page.waitForFunction(() => document.body.dataset.rrcState === 'done', null, { timeout: 120000 });
  const s = await page.evaluate(async ([id, until, before]) => {
    new Function(before)();
    const finished = new Function(`return (${until})`);
    const t0 = performance.now();
    document.getElementById(id).click();
    while (!finished()) await new Promise((r) => setTimeout(r, 20));
    return (performance.now() - t0) / 1000;
  }, [button, done, setup]);
  await page.close();
  return s;
}

const CASES = [
  ['speed sweep of the chip seal (6 runs)', 'sweep-speed', "document.body.dataset.sweepState === 'done'"],
  ['"Compute all samples" (3 surfaces)', 'compare-all', "/All samples computed/.test(document.getElementById('compare-progress').textContent) && document.body.dataset.rrcState === 'done'"],
  ['band study of the chip seal (87 runs)', 'bands-run', "document.body.dataset.bandsState === 'done'"],
  ['the example campaign with the model (30 surfaces)', 'campaign-example', "document.body.dataset.campaignState === 'done'",
    "document.getElementById('campaign-run-model').checked = true"],
];

try {
  const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
  const size = await (async () => {
    const page = await site.browser.newPage();
    await page.goto(`${site.base}/`);
    const n = await page.evaluate(async () => (await import('/www/job.js')).poolSize());
    await page.close();
    return n;
  })();
  console.log(`machine: ${cpus()[0].model}, ${cpus().length} cores; pool of ${size} workers; ${rounds} rounds, alternated`);
  for (const [what, button, done, setup] of CASES.filter(([w]) => w.includes(only))) {
    const times = sites.map(() => ({ one: [], pool: [] }));
    for (let k = 0; k < rounds; k++) {
      for (const [i, [, at]] of sites.entries()) {
        times[i].one.push(await seconds(at, 1, button, done, setup));
        times[i].pool.push(await seconds(at, null, button, done, setup));
      }
    }
    for (const [i, [name]] of sites.entries()) {
      const { one, pool } = times[i];
      console.log(`${what}${sites.length > 1 ? ` [${name}]` : ''}: one worker ${one.map((x) => x.toFixed(2)).join(', ')} s; pool ${pool.map((x) => x.toFixed(2)).join(', ')} s; ` +
        `medians ${median(one).toFixed(2)} / ${median(pool).toFixed(2)} s, ratio ${(median(pool) / median(one)).toFixed(2)}`);
    }
  }
} finally {
  for (const [, at] of sites) await at.close();
}
