// The browser against native, the same runs on each side (docs/performance.md, "Browser"):
//
//   - "study full" / "study paper": the paper's 36 runs under post.contact "full" and "paper";
//   - "default run": the scenario {} (one run).
//
// On three engines, with the same number of threads on each side:
//
//   - native: the release CLI (`errant study --json --contact C`, `errant run`); with N threads,
//     the 36 cases (the core's studyCases(), each scenario whole) as `errant run` processes, N at
//     a time, as the page runs them (each with its trajectory);
//   - node: the wasm package of the page's build (target/web/pkg-node): studySummary(C) and
//     run('{}') on the main thread; with N threads, the 36 cases through run() on N
//     worker_threads (each loads the package), their digests back;
//   - chromium: the page's own worker pool (web/js/engine.js, Engine(N)) in headless Chromium,
//     and the page itself (index.html: its study, stats.studyMs, cold).
//
// Each figure is the minimum over ERRANT_BENCH_REPEATS (default 3) repeats, wall time; the node
// and Chromium pools are warmed once (first, cold figure printed beside it). Every run's digest
// is checked against native's, so each side did the same work. The machine's load average is
// printed before and after. Run by tools/browser-bench.sh (which builds and serves); alone:
//
//   ERRANT_CLI=target/release/errant ERRANT_PKG_NODE=target/web/pkg-node \
//   ERRANT_URL=http://127.0.0.1:8080/ node tools/browser-bench.mjs
import { spawn, spawnSync } from 'node:child_process';
import { readFileSync, mkdtempSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { loadavg, tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { Worker } from 'node:worker_threads';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const cli = path.resolve(root, process.env.ERRANT_CLI || 'target/release/errant');
const pkg = path.resolve(root, process.env.ERRANT_PKG_NODE || 'target/web/pkg-node');
const url = process.env.ERRANT_URL || '';
const repeats = Number(process.env.ERRANT_BENCH_REPEATS || 3);
const threads = (process.env.ERRANT_BENCH_THREADS || '1,2').split(',').map(Number);
const engines = (process.env.ERRANT_BENCH_ENGINES || 'native,node,chromium').split(',');
const chromiumFlags = (process.env.ERRANT_BENCH_JS_FLAGS || '').trim();

const errant = createRequire(import.meta.url)(path.join(pkg, 'errant_wasm.js'));
const cases = errant.studyCases();
const CONTACTS = ['full', 'paper'];
/** The 36 scenarios under one contact model, as JSON text. */
const scenarios = (contact) => cases.map((c) => JSON.stringify({ ...c.scenario, post: { ...c.scenario.post, contact } }));

const load = () => loadavg().map((x) => x.toFixed(2)).join(' ');
const min = (xs) => Math.min(...xs);

/** Minimum wall time (ms) of `f` over `repeats` calls; f returns a digest list to compare. */
async function best(f, { warm = 0 } = {}) {
  const times = [];
  let digests;
  for (let i = 0; i < warm + repeats; i++) {
    const t0 = performance.now();
    digests = await f();
    const ms = performance.now() - t0;
    if (i >= warm) times.push(ms);
    else times.cold = ms;
  }
  return { ms: min(times), cold: times.cold, digests };
}

// ------------------------------------------------------------------ native

function cliOut(args, input) {
  return new Promise((resolve, reject) => {
    const p = spawn(cli, args, { stdio: ['pipe', 'pipe', 'inherit'] });
    const chunks = [];
    p.stdout.on('data', (c) => chunks.push(c));
    p.on('error', reject);
    p.on('close', (code) => (code === 0 ? resolve(Buffer.concat(chunks).toString('utf8')) : reject(new Error(`errant ${args.join(' ')}: exit ${code}`))));
    p.stdin.end(input);
  });
}

/** `jobs` run with at most `n` at a time, results in order. */
async function pool(jobs, n, run) {
  const out = new Array(jobs.length);
  let next = 0;
  await Promise.all(Array.from({ length: n }, async () => {
    while (next < jobs.length) {
      const i = next++;
      out[i] = await run(jobs[i], i);
    }
  }));
  return out;
}

const native = {
  study: async (contact) => JSON.parse(await cliOut(['study', '--json', '--contact', contact], '')).runs.map((r) => r.digest),
  runs: async (contact, n) => pool(scenarios(contact), n, async (s) => JSON.parse(await cliOut(['run'], s)).digest),
  run: async () => [JSON.parse(await cliOut(['run'], '{}')).digest],
};

// ------------------------------------------------------------------ node (wasm)

/** N worker_threads, each loading the nodejs package (tools/browser-bench-worker.cjs). */
async function nodePool(n) {
  const t0 = performance.now();
  const workers = [];
  for (let i = 0; i < n; i++) {
    const w = new Worker(path.join(root, 'tools/browser-bench-worker.cjs'), { workerData: { pkg } });
    await new Promise((resolve, reject) => { w.once('message', resolve); w.once('error', reject); });
    workers.push(w);
  }
  const call = (w, op, arg) => new Promise((resolve, reject) => {
    w.once('message', (m) => (m.ok ? resolve(m.value) : reject(new Error(m.error))));
    w.postMessage({ op, arg });
  });
  return { startMs: performance.now() - t0, each: workers, call, close: () => Promise.all(workers.map((w) => w.terminate())) };
}

/** The 36 run() on N node workers: each worker loops over the shared queue. */
async function nodeRuns(p, list) {
  const out = new Array(list.length);
  let next = 0;
  await Promise.all(p.each.map(async (w) => {
    while (next < list.length) {
      const i = next++;
      out[i] = await p.call(w, 'run', list[i]);
    }
  }));
  return out;
}

// ------------------------------------------------------------------ chromium

async function chromium(report) {
  const { chromium: pw } = await import('playwright-core');
  const profile = mkdtempSync(path.join(tmpdir(), 'errant-bench-'));
  const args = ['--no-sandbox', '--headless', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'];
  if (chromiumFlags) args.push(`--js-flags=${chromiumFlags}`);
  const context = await pw.launchPersistentContext(profile, { executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true, args });
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    // The page itself, cold, in a fresh page each time: its own study figure.
    const pageStudy = [];
    for (let i = 0; i < repeats; i++) {
      const p = await context.newPage();
      p.on('pageerror', (e) => errors.push(e.message));
      await p.goto(url);
      await p.waitForSelector('body[data-state=ready], body[data-state=error]', { timeout: 600_000 });
      const stats = await p.evaluate(() => ({ state: document.body.dataset.state, ...window.errantStats }));
      if (stats.state !== 'ready') throw new Error(`the page ended in state ${stats.state}: ${errors.join('; ')}`);
      pageStudy.push(stats);
      await p.close();
    }
    const ps = pageStudy.reduce((a, b) => (b.studyMs < a.studyMs ? b : a));
    report('chromium', `page: study ${ps.studyRuns} runs`, ps.studyMs, { note: `workers ${ps.workers}, wasm ready ${ps.wasmReadyMs.toFixed(0)} ms after start, ${ps.studyCpuMs.toFixed(0)} ms of calls on workers` });
    // The page's worker pool on a page of the same origin with nothing else running.
    await page.goto(new URL('pkg/errant_wasm.d.ts', url).href);
    for (const n of threads) {
      const out = await page.evaluate(async ({ n, repeats, lists }) => {
        const { Engine } = await import('/js/engine.js');
        const t0 = performance.now();
        const engine = new Engine(n);
        await Promise.all(engine.workers.map(() => engine.call('info')));
        const startMs = performance.now() - t0;
        const res = { startMs };
        const time = async (name, f) => {
          const times = [];
          let digests;
          for (let i = 0; i < repeats + 1; i++) {
            const t = performance.now();
            digests = await f();
            times.push(performance.now() - t);
          }
          res[name] = { cold: times[0], ms: Math.min(...times.slice(1)), digests };
        };
        for (const [contact, list] of Object.entries(lists)) {
          await time(`runs ${contact}`, () => Promise.all(list.map(async (s) => (await engine.call('run', s)).value.digest)));
          if (n === 1) await time(`study ${contact}`, async () => (await engine.call('studySummary', contact)).value.runs.map((r) => r.digest));
        }
        if (n === 1) await time('run', async () => [(await engine.call('run', '{}')).value.digest]);
        engine.workers.forEach((w) => w.worker.terminate());
        return res;
      }, { n, repeats, lists: Object.fromEntries(CONTACTS.map((c) => [c, scenarios(c)])) });
      report('chromium', `pool start, ${n} workers`, out.startMs);
      for (const [k, v] of Object.entries(out)) if (k !== 'startMs') report('chromium', k, v.ms, { n, cold: v.cold, digests: v.digests });
    }
    if (errors.length) throw new Error(errors.join('; '));
  } finally {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
  }
}

// ------------------------------------------------------------------ the table

const rows = [];
const reference = new Map();
function report(engine, what, ms, { n = 1, cold, digests, note } = {}) {
  const key = `${what}|${n}`;
  if (digests) {
    if (engine === 'native') reference.set(key, digests);
    else if (reference.has(key) && JSON.stringify(reference.get(key)) !== JSON.stringify(digests)) {
      throw new Error(`${engine} ${what} (${n} threads): digests differ from native's`);
    }
  }
  rows.push({ engine, what, n, ms, cold, note });
  const nat = rows.find((r) => r.engine === 'native' && r.what === what && r.n === n);
  const ratio = nat && engine !== 'native' ? `  ${(ms / nat.ms).toFixed(2)}x native` : '';
  const c = cold !== undefined ? `  (first ${cold.toFixed(0)} ms)` : '';
  console.log(`${engine.padEnd(8)} ${what.padEnd(26)} ${String(n).padStart(2)} thr ${ms.toFixed(0).padStart(7)} ms${ratio}${c}${note ? `  ${note}` : ''}`);
}

console.log(`# load average before: ${load()}; ${repeats} repeats, minimum; threads ${threads.join(', ')}`);
if (engines.includes('native')) {
  for (const contact of CONTACTS) {
    const r = await best(() => native.study(contact));
    report('native', `study ${contact}`, r.ms, { digests: r.digests });
  }
  const r = await best(native.run);
  report('native', 'run', r.ms, { digests: r.digests });
  for (const n of threads) {
    for (const contact of CONTACTS) {
      const x = await best(() => native.runs(contact, n));
      report('native', `runs ${contact}`, x.ms, { n, digests: x.digests });
    }
  }
}
if (engines.includes('node')) {
  for (const contact of CONTACTS) {
    const r = await best(() => errant.studySummary(contact).runs.map((x) => x.digest), { warm: 1 });
    report('node', `study ${contact}`, r.ms, { cold: r.cold, digests: r.digests });
  }
  const r = await best(() => [errant.run('{}').digest], { warm: 1 });
  report('node', 'run', r.ms, { cold: r.cold, digests: r.digests });
  for (const n of threads) {
    const p = await nodePool(n);
    report('node', `pool start, ${n} workers`, p.startMs);
    for (const contact of CONTACTS) {
      const list = scenarios(contact);
      const x = await best(() => nodeRuns(p, list), { warm: 1 });
      report('node', `runs ${contact}`, x.ms, { n, cold: x.cold, digests: x.digests });
    }
    await p.close();
  }
}
if (engines.includes('chromium') && url) await chromium(report);
console.log(`# load average after: ${load()}`);
