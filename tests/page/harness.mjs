// What the page tests share: the served page in Debian's headless
// Chromium, the native CLI to compare with, and the page's states to wait on.

import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';

export const root = fileURLToPath(new URL('../..', import.meta.url));
export const artifacts = join(root, 'test-artifacts');
export const samples = join(root, 'www', 'samples');

export const DESK = { width: 1366, height: 900 };
export const PHONE = { width: 390, height: 844 };

export { startSite } from '../../scripts/site.mjs';

/** Opens every collapsed group of parameters, as a user who sets them has it. */
export async function expandAll(page) {
  await page.evaluate(() => {
    for (const d of document.querySelectorAll('details')) d.open = true;
  });
}

/**
 * The page at `viewport` once its first surface is computed (metrics and
 * RRC), with its console errors collected in `problems`.
 */
export async function openPage(site, viewport = DESK, { expand = true, path = '/', workers = null } = {}) {
  const page = await site.browser.newPage({ viewport, hasTouch: viewport.width < 600 });
  // The pools' size (www/job.js poolSize), for a test that needs one order of runs.
  if (workers) await page.addInitScript((n) => { globalThis.TEXROLL_WORKERS = n; }, workers);
  const problems = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  page.on('pageerror', (e) => problems.push(e.message));
  await page.goto(`${site.base}${path}`);
  await rrcDone(page);
  if (expand) await expandAll(page);
  return { page, problems };
}

/** Waits for the simulation to end (a result or an error). */
export async function rrcDone(page, timeout = 120000) {
  await page.waitForFunction(() => ['done', 'error', 'cancelled'].includes(document.body.dataset.rrcState), null, { timeout });
}

/** Clears the page's simulation state, so that the next wait is for the next run. */
export const resetRrcState = (page) => page.evaluate(() => { document.body.dataset.rrcState = ''; });

/** `texroll <args> --json` of the native core (scripts/test.sh built it). */
export function cliJson(...args) {
  const bin = process.env.TEXROLL_BIN ?? join(root, 'target', 'ci', 'texroll');
  if (!existsSync(bin)) throw new Error(`${bin} is missing: run scripts/test.sh (cargo test --profile ci builds it)`);
  return JSON.parse(execFileSync(bin, [...args, '--json'], { encoding: 'utf8', maxBuffer: 256 * 1024 * 1024 }));
}

/** The answer card: its state, title, fields and verdict. */
export function answerCard(page) {
  return page.evaluate(() => ({
    state: document.getElementById('answer').dataset.state,
    title: document.getElementById('answer-name').textContent,
    fields: Object.fromEntries([...document.querySelectorAll('[data-answer]')].map((d) => [d.dataset.answer, d.textContent])),
    verdict: document.getElementById('answer-verdict').textContent,
  }));
}

/** The comparison's rows as shown, one object of cells per row. */
export function comparisonOnPage(page) {
  return page.$$eval('#compare-body tr', (trs) => trs.map((tr) =>
    Object.fromEntries([...tr.children].map((c) => [c.dataset.col, c.textContent]))));
}

/**
 * An area scan made of the bundled random macrotexture: 45 lines 5 mm
 * apart, every second line a random-phase surrogate of it (`texroll synth
 * --surrogate-of`), so that the columns under the tread differ. Returns
 * the .xyz file and the sample its even lines are (the centre line, y = 110 mm).
 */
export function areaScanFile(name) {
  const bin = process.env.TEXROLL_BIN ?? join(root, 'target', 'ci', 'texroll');
  const sample = join(samples, 'generated_random_macrotexture.txt');
  const surrogate = join(artifacts, `${name}-surrogate.csv`);
  execFileSync(bin, ['synth', '--surrogate-of', sample, '--seed', '4', '--out', surrogate]);
  const read = (file, sep, scale) => readFileSync(file, 'utf8').split('\n').filter((l) => /^-?\d/.test(l))
    .map((l) => l.split(sep).map((v) => Number(v.replace(',', '.')) * scale));
  const a = read(sample, ';', 1e-3); // µm → mm
  const b = read(surrogate, ',', 1);
  const rows = ['x (mm),y (mm),z (mm)'];
  for (let iy = 0; iy < 45; iy++) {
    const line = iy % 2 ? b : a;
    for (let k = 0; k < a.length; k++) rows.push(`${a[k][0].toFixed(3)},${iy * 5},${line[k][1].toFixed(5)}`);
  }
  const file = join(artifacts, `${name}.xyz`);
  writeFileSync(file, rows.join('\n') + '\n');
  return { file, sample };
}

/**
 * The WCAG 2 A/AA violations axe-core finds on the page, as {id, nodes};
 * Plotly's own drawing (SVG text over plots, its mode bar) is third-party
 * and left out.
 */
export async function axeViolations(page) {
  await page.addScriptTag({ content: readFileSync(join(root, 'node_modules', 'axe-core', 'axe.min.js'), 'utf8') });
  return page.evaluate(async () => {
    const r = await window.axe.run({ exclude: [['.js-plotly-plot']] }, { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa'] } });
    return r.violations.map((v) => ({ id: v.id, nodes: v.nodes.slice(0, 3).map((n) => n.target.join(' ')) }));
  });
}
