// The page's worker pool (issue 31): several surfaces and a sweep's points
// run across one worker per core, their results placed in input order, and
// cancel stops them all. Speed is measured by scripts/bench-pool.mjs, not here.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { rrcText } from '../../www/format.js';
import { cliJson, comparisonOnPage, openPage, resetRrcState, rrcDone, samples, startSite } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => site?.close());

test('dropped files run across the pool: their rows in the order dropped, each with the CLI\'s RRC, the last one shown', async () => {
  const { page, problems } = await openPage(site);
  const lanes = await page.evaluate(async () => Math.min((await import('/www/job.js')).poolSize(), 2));
  // The slow one first: with two workers the sine ends first, and its row must still come second.
  const files = ['generated_random_macrotexture.txt', 'generated_sine_10mm.csv'].map((n) => join(samples, n));
  await resetRrcState(page);
  await page.setInputFiles('#file', files);
  await page.waitForFunction((n) => new RegExp(`2 files on ${n} worker`).test(document.getElementById('compare-progress').textContent), lanes);
  await page.waitForFunction(() => document.getElementById('compare-progress').textContent === 'All files computed.', null, { timeout: 180000 });
  await rrcDone(page);
  const rows = (await comparisonOnPage(page)).map((r) => [r.name, r.rrc_total]);
  assert.deepEqual(rows.map((r) => r[0]), ['captif_chipseal_station1.dat', 'generated_random_macrotexture.txt', 'generated_sine_10mm.csv']);
  for (const [name, shown] of rows) assert.equal(shown, rrcText(cliJson('rrc', join(samples, name)).rrc_total), name);
  // The last surface is the page's: its answer, as a single run shows it.
  assert.match(await page.textContent('#answer-name'), /^generated_sine_10mm\.csv$/);
  assert.equal(await page.textContent('[data-answer="rrc_total"]'), rows[2][1]);
  assert.deepEqual(problems, []);
  await page.close();
});

test('a surface picked while a batch runs stays on the page when the batch ends', async () => {
  const { page, problems } = await openPage(site);
  await resetRrcState(page);
  await page.click('#compare-all');
  await page.waitForFunction(() => /on \d worker/.test(document.getElementById('compare-progress').textContent));
  // The macrotexture, picked during the batch (whose last surface is the sine).
  await page.click('[data-sample="generated_random_macrotexture.txt"]');
  await page.waitForFunction(() => /^All samples computed; generated_random_macrotexture\.txt stays on the page\.$/.test(document.getElementById('compare-progress').textContent), null, { timeout: 180000 });
  await page.waitForFunction(() => document.getElementById('answer').dataset.state === 'done', null, { timeout: 120000 });
  assert.equal(await page.textContent('#answer-name'), 'generated_random_macrotexture.txt');
  assert.equal(await page.textContent('[data-answer="rrc_total"]'), rrcText(cliJson('rrc', join(samples, 'generated_random_macrotexture.txt')).rrc_total));
  // The batch's rows are all there, each once.
  const names = (await comparisonOnPage(page)).map((r) => r.name);
  assert.deepEqual([...names].sort(), ['captif_chipseal_station1.dat', 'generated_random_macrotexture.txt', 'generated_sine_10mm.csv']);
  assert.deepEqual(problems, []);
  await page.close();
});

/**
 * "Compute all samples" on one worker, so that the order is fixed: the
 * shown surface (the sine) runs first; returns once its answer is drawn.
 */
async function batchUntilTheSineIsDrawn() {
  const opened = await openPage(site, undefined, { workers: 1 });
  await opened.page.click('#compare-all');
  await opened.page.waitForFunction(() => document.getElementById('answer-name').textContent === 'generated_sine_10mm.csv'
    && document.getElementById('answer').dataset.state === 'done', null, { timeout: 120000 });
  return opened;
}

test('a batch shows its last surface as soon as that run is in, and its answer against the rest once they are', async () => {
  const { page, problems } = await batchUntilTheSineIsDrawn();
  // Drawn while the others still run (how many are left depends on the machine's speed).
  assert.match(await page.textContent('#compare-progress'), /^[12] of 3 samples computed \(1 worker\)…$/);
  assert.equal(await page.evaluate(() => document.body.dataset.rrcState), 'running');
  assert.equal(await page.isVisible('#rrc-cancel'), true, 'the rest of the batch can still be cancelled');
  await page.waitForFunction(() => document.getElementById('compare-progress').textContent === 'All samples computed.', null, { timeout: 180000 });
  assert.equal(await page.evaluate(() => document.body.dataset.rrcState), 'done');
  assert.equal(await page.isVisible('#rrc-cancel'), false);
  const rows = await comparisonOnPage(page);
  assert.deepEqual(rows.map((r) => r.name), ['captif_chipseal_station1.dat', 'generated_random_macrotexture.txt', 'generated_sine_10mm.csv']);
  // The verdict is against the rows that came in after the sine was shown:
  // when it was drawn only the page's first surface (the chip seal) was there.
  const others = rows.filter((r) => r.name !== 'generated_sine_10mm.csv');
  const best = others.reduce((a, b) => (Number(b.rrc_total) < Number(a.rrc_total) ? b : a));
  assert.equal(best.name, 'generated_random_macrotexture.txt', 'the surface the verdict must name came in after the sine');
  const verdict = await page.textContent('#answer-verdict');
  assert.match(verdict, /generated_random_macrotexture\.txt/);
  assert.deepEqual(problems, []);
  await page.close();
});

test('a batch cancelled after its shown surface was drawn keeps that surface and the runs that ended', async () => {
  const { page, problems } = await batchUntilTheSineIsDrawn();
  await page.waitForFunction(() => document.body.dataset.rrcState === 'running');
  await page.click('#rrc-cancel');
  await page.waitForFunction(() => /^Batch cancelled/.test(document.getElementById('compare-progress').textContent), null, { timeout: 60000 });
  assert.match(await page.textContent('#compare-progress'), /^Batch cancelled; [12] of 3 samples computed, in the comparison\.$/);
  // The sine stays the page's, with the CLI's number, and its row is kept.
  assert.equal(await page.textContent('#answer-name'), 'generated_sine_10mm.csv');
  const sine = rrcText(cliJson('rrc', join(samples, 'generated_sine_10mm.csv')).rrc_total);
  assert.equal(await page.textContent('[data-answer="rrc_total"]'), sine);
  const rows = await comparisonOnPage(page);
  assert.equal(rows.find((r) => r.name === 'generated_sine_10mm.csv')?.rrc_total, sine);
  assert.equal(await page.evaluate(() => document.body.dataset.rrcState), 'done');
  assert.deepEqual(problems, []);
  await page.close();
});

test('a sweep across the pool is cancelled as a whole, and the next one runs', async () => {
  const { page, problems } = await openPage(site);
  await page.click('#sweep-speed');
  await page.waitForFunction(() => document.body.dataset.sweepState === 'running');
  await page.click('#sweep-cancel');
  await page.waitForFunction(() => document.body.dataset.sweepState === 'cancelled', null, { timeout: 30000 });
  assert.match(await page.textContent('#sweep-status'), /Speed sweep cancelled/);
  await page.click('#sweep-load');
  await page.waitForFunction(() => ['done', 'error'].includes(document.body.dataset.sweepState), null, { timeout: 300000 });
  assert.equal(await page.evaluate(() => document.body.dataset.sweepState), 'done');
  assert.equal(JSON.parse(await page.getAttribute('#plot-sweep', 'data-points')).length, 5);
  assert.deepEqual(problems, []);
  await page.close();
});
