// The browser against native, the same runs on each side (docs/performance.md, "Browser"):
//
//   - "study C": the paper's 36 runs under post.contact C ("full", "paper") in one call, one
//     thread: `errant study --json --contact C` / studySummary(C);
//   - "runs C": the same 36 cases (the core's studyCases(), each scenario whole) one run() each,
//     with its trajectory, as the page runs them, N at a time: N `errant run` processes / N
//     node worker_threads / the page's worker pool (web/js/engine.js) with N workers;
//   - "run": the scenario {} (one run, one thread);
//   - "page's jobs": what the page queues for its study (the summary under each reading, then the
//     36 full runs), N at a time, on each engine; "before": the order the page had before
//     (the full summary, the 36 runs, then the paper's summary alone);
//   - "page": the page itself (index.html) in a fresh tab, its own study figure (stats.studyMs).
//
// On three engines: native (the release CLI), node (the page's wasm build, target/web/pkg-node)
// and Chromium (headless, Debian's, the page's own worker pool and module). The machine is shared:
// the engines take turns within each round (native, node, Chromium, for every workload), so a
// burst of load falls on all of them alike, and each figure is the minimum over the rounds after a
// first (warm-up) round, whose figure is printed as "first". Wall time, ms; native and node also
// CPU time (user + system, the processes' own, over all their threads). Every run's digest is
// checked against native's, so each side did the same work. Run by tools/browser-bench.sh (which
// builds and serves); alone:
//
//   ERRANT_CLI=target/release/errant ERRANT_PKG_NODE=target/web/pkg-node \
//   ERRANT_URL=http://127.0.0.1:8080/ node tools/browser-bench.mjs
//
// ERRANT_BENCH_ROUNDS (default 3, after the warm-up), ERRANT_BENCH_THREADS (default 1,2),
// ERRANT_BENCH_ENGINES (default native,node,chromium), ERRANT_BENCH_JS_FLAGS (V8 flags for node's
// workers and Chromium, e.g. --no-liftoff), ERRANT_BENCH_PAGE=0 (no page loads).
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { loadavg, tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { Worker } from 'node:worker_threads';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const cli = path.resolve(root, process.env.ERRANT_CLI || 'target/release/errant');
const pkg = path.resolve(root, process.env.ERRANT_PKG_NODE || 'target/web/pkg-node');
const url = process.env.ERRANT_URL || '';
const rounds = Number(process.env.ERRANT_BENCH_ROUNDS || 3);
const threads = (process.env.ERRANT_BENCH_THREADS || '1,2').split(',').map(Number);
const engines = (process.env.ERRANT_BENCH_ENGINES || 'native,node,chromium').split(',').filter((e) => e !== 'chromium' || url);
const jsFlags = (process.env.ERRANT_BENCH_JS_FLAGS || '').trim();
const pageLoads = process.env.ERRANT_BENCH_PAGE !== '0';

const errant = createRequire(import.meta.url)(path.join(pkg, 'errant_wasm.js'));
const cases = errant.studyCases();
const CONTACTS = ['full', 'paper'];
/** The 36 scenarios under one contact model, as JSON text. */
const scenarios = (contact) => cases.map((c) => JSON.stringify({ ...c.scenario, post: { ...c.scenario.post, contact } }));
// What the page queues for its study, in its order (web/app.js studyNow, web/js/engine.js
// runStudy): the core's summary under each reading, then the 36 full-contact runs for their
// trajectories.
const fullRuns = scenarios('full').map((s) => ({ op: 'run', arg: s }));
const pageJobs = [{ op: 'study', arg: 'paper' }, { op: 'study', arg: 'full' }, ...fullRuns];
// The page's order before it queued the paper's reading first: that summary last, alone.
const pageJobsBefore = [{ op: 'study', arg: 'full' }, ...fullRuns, { op: 'study', arg: 'paper' }];
const load = () => loadavg().map((x) => x.toFixed(2)).join(' ');

/** `jobs` through `run`, at most `n` at a time, results in order. */
async function pool(jobs, n, run) {
  const out = new Array(jobs.length);
  let next = 0;
  await Promise.all(Array.from({ length: n }, async (_, k) => {
    while (next < jobs.length) {
      const i = next++;
      out[i] = await run(jobs[i], k);
    }
  }));
  return out;
}

// ------------------------------------------------------------------ native

/** The CLI's stdout and its CPU seconds (user + system, from /proc at exit via `time -f`). */
function cliOut(args, input) {
  return new Promise((resolve, reject) => {
    const p = spawn('/usr/bin/time', ['-f', '%U %S', cli, ...args], { stdio: ['pipe', 'pipe', 'pipe'] });
    const out = [];
    const err = [];
    p.stdout.on('data', (c) => out.push(c));
    p.stderr.on('data', (c) => err.push(c));
    p.on('error', reject);
    p.on('close', (code) => {
      const lines = Buffer.concat(err).toString('utf8').trim().split('\n');
      const [user, sys] = lines.pop().split(' ').map(Number);
      if (code !== 0) reject(new Error(`errant ${args.join(' ')}: exit ${code}: ${lines.join('\n')}`));
      else resolve({ text: Buffer.concat(out).toString('utf8'), cpuMs: 1000 * (user + sys) });
    });
    p.stdin.end(input);
  });
}

async function nativeTimed(f) {
  const t0 = performance.now();
  const { digests, cpuMs } = await f();
  return { ms: performance.now() - t0, cpuMs, digests };
}

const native = {
  study: (contact) => nativeTimed(async () => {
    const r = await cliOut(['study', '--json', '--contact', contact], '');
    return { digests: JSON.parse(r.text).runs.map((x) => x.digest), cpuMs: r.cpuMs };
  }),
  runs: (contact, n) => nativeTimed(async () => {
    const rs = await pool(scenarios(contact), n, (s) => cliOut(['run'], s));
    return { digests: rs.map((r) => JSON.parse(r.text).digest), cpuMs: rs.reduce((a, r) => a + r.cpuMs, 0) };
  }),
  /** The page's jobs (pageJobs), `n` at a time, in its order. */
  page: (n, jobs) => nativeTimed(async () => {
    const rs = await pool(jobs, n, (j) => (j.op === 'study' ? cliOut(['study', '--json', '--contact', j.arg], '') : cliOut(['run'], j.arg)));
    return { digests: rs.map((r, i) => (jobs[i].op === 'study' ? JSON.parse(r.text).runs.map((x) => x.digest).join(',') : JSON.parse(r.text).digest)), cpuMs: rs.reduce((a, r) => a + r.cpuMs, 0) };
  }),
  run: () => nativeTimed(async () => {
    const r = await cliOut(['run'], '{}');
    return { digests: [JSON.parse(r.text).digest], cpuMs: r.cpuMs };
  }),
};

// ------------------------------------------------------------------ node (wasm)

function nodeTimed(f) {
  const c0 = process.cpuUsage();
  const t0 = performance.now();
  return Promise.resolve(f()).then((digests) => {
    const c = process.cpuUsage(c0);
    return { ms: performance.now() - t0, cpuMs: (c.user + c.system) / 1000, digests };
  });
}

/** N worker_threads, each loading the nodejs package (tools/browser-bench-worker.cjs). */
async function nodePool(n) {
  const execArgv = jsFlags ? jsFlags.split(/\s+/) : [];
  const workers = [];
  for (let i = 0; i < n; i++) {
    const w = new Worker(path.join(root, 'tools/browser-bench-worker.cjs'), { workerData: { pkg }, execArgv });
    await new Promise((resolve, reject) => { w.once('message', resolve); w.once('error', reject); });
    workers.push(w);
  }
  const call = (w, arg, op = 'run') => new Promise((resolve, reject) => {
    w.once('message', (m) => (m.ok ? resolve(m.value) : reject(new Error(m.error))));
    w.postMessage({ op, arg });
  });
  return {
    runs: (list) => pool(list, n, (s, k) => call(workers[k], s)),
    page: (jobs) => pool(jobs, n, (j, k) => call(workers[k], j.arg, j.op)),
    close: () => Promise.all(workers.map((w) => w.terminate())),
  };
}

// ------------------------------------------------------------------ chromium

const CHROMIUM_ARGS = ['--no-sandbox', '--headless', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

async function openChromium() {
  const { chromium } = await import('playwright-core');
  const profile = mkdtempSync(path.join(tmpdir(), 'errant-bench-'));
  const args = jsFlags ? [...CHROMIUM_ARGS, `--js-flags=${jsFlags}`] : CHROMIUM_ARGS;
  const context = await chromium.launchPersistentContext(profile, { executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true, args });
  const errors = [];
  const page = context.pages()[0] ?? (await context.newPage());
  page.on('pageerror', (e) => errors.push(e.message));
  // A document of the page's origin with nothing of the page running: the pools live here.
  await page.goto(new URL('pkg/errant_wasm.d.ts', url).href);
  const startMs = await page.evaluate(async (sizes) => {
    const { Engine } = await import('/js/engine.js');
    /** @type {Record<number, any>} */
    const pools = {};
    const out = {};
    for (const n of sizes) {
      const t0 = performance.now();
      pools[n] = new Engine(n);
      await Promise.all(pools[n].workers.map(() => pools[n].call('info')));
      out[n] = performance.now() - t0;
    }
    window.benchPools = pools;
    return out;
  }, threads.includes(1) ? threads : [1, ...threads]);
  /** One pool call, timed inside the page. */
  const inPage = (op, n, arg) => page.evaluate(async ({ op, n, arg }) => {
    const engine = window.benchPools[n];
    const t0 = performance.now();
    let digests;
    if (op === 'runs') digests = await Promise.all(arg.map(async (s) => (await engine.call('run', s)).value.digest));
    else if (op === 'page') digests = await Promise.all(arg.map(async (j) => (j.op === 'study' ? (await engine.call('studySummary', j.arg)).value.runs.map((r) => r.digest).join(',') : (await engine.call('run', j.arg)).value.digest)));
    else if (op === 'study') digests = (await engine.call('studySummary', arg)).value.runs.map((r) => r.digest);
    else digests = [(await engine.call('run', arg)).value.digest];
    return { ms: performance.now() - t0, digests };
  }, { op, n, arg });
  /** The page itself in a fresh tab: its stats once it is ready. */
  const pageStudy = async () => {
    const p = await context.newPage();
    p.on('pageerror', (e) => errors.push(e.message));
    try {
      await p.goto(url);
      await p.waitForSelector('body[data-state=ready], body[data-state=error]', { timeout: 600_000 });
      const stats = await p.evaluate(() => ({ state: document.body.dataset.state, ...window.errantStats }));
      if (stats.state !== 'ready') throw new Error(`the page ended in state ${stats.state}: ${errors.join('; ')}`);
      return stats;
    } finally {
      await p.close();
    }
  };
  return {
    startMs,
    inPage,
    pageStudy,
    errors,
    close: async () => {
      await context.close();
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

// ------------------------------------------------------------------ the rounds

console.log(`# load average before: ${load()}; ${rounds} rounds after a warm-up round, minimum; threads ${threads.join(', ')}${jsFlags ? `; V8 flags ${jsFlags}` : ''}`);
const nodePools = {};
if (engines.includes('node')) for (const n of threads) {
  const t0 = performance.now();
  nodePools[n] = await nodePool(n);
  console.log(`node     pool of ${n} worker_threads started in ${(performance.now() - t0).toFixed(0)} ms`);
}
const browser = engines.includes('chromium') ? await openChromium() : null;
if (browser) for (const [n, ms] of Object.entries(browser.startMs)) console.log(`chromium pool of ${n} workers (engine.js) started in ${ms.toFixed(0)} ms`);

/** The workloads: name, threads, and how each engine does it. */
const workloads = [];
for (const contact of CONTACTS) {
  workloads.push({
    what: `study ${contact}`, n: 1,
    native: () => native.study(contact),
    node: () => nodeTimed(() => errant.studySummary(contact).runs.map((r) => r.digest)),
    chromium: () => browser.inPage('study', 1, contact),
  });
}
workloads.push({
  what: 'run {}', n: 1,
  native: () => native.run(),
  node: () => nodeTimed(() => [errant.run('{}').digest]),
  chromium: () => browser.inPage('run', 1, '{}'),
});
for (const n of threads) for (const contact of CONTACTS) {
  const list = scenarios(contact);
  workloads.push({
    what: `runs ${contact}`, n,
    native: () => native.runs(contact, n),
    node: () => nodeTimed(() => nodePools[n].runs(list)),
    chromium: () => browser.inPage('runs', n, list),
  });
}

for (const n of threads) {
  for (const [what, jobs] of [["page's jobs", pageJobs], ['  before', pageJobsBefore]]) {
    if (n === 1 && jobs === pageJobsBefore) continue;
    workloads.push({
      what, n,
      native: () => native.page(n, jobs),
      node: () => nodeTimed(() => nodePools[n].page(jobs)),
      chromium: () => browser.inPage('page', n, jobs),
    });
  }
}

/** results[what|n][engine] = {first, ms, cpuMs} */
const results = new Map();
const pages = [];
for (let round = 0; round <= rounds; round++) {
  for (const w of workloads) {
    const key = `${w.what}|${w.n}`;
    if (!results.has(key)) results.set(key, { w, by: {} });
    const entry = results.get(key);
    for (const engine of engines) {
      const r = await w[engine]();
      if (engine === 'native') entry.digests = r.digests;
      else if (entry.digests && JSON.stringify(entry.digests) !== JSON.stringify(r.digests)) {
        throw new Error(`${engine}, ${w.what} (${w.n} threads): the digests differ from native's`);
      }
      const b = (entry.by[engine] ??= { first: r.ms, ms: Infinity, cpuMs: Infinity });
      if (round > 0) {
        b.ms = Math.min(b.ms, r.ms);
        if (r.cpuMs !== undefined) b.cpuMs = Math.min(b.cpuMs, r.cpuMs);
      }
    }
  }
  if (browser && pageLoads) pages.push(await browser.pageStudy());
  process.stderr.write(`# round ${round} done, load ${load()}\n`);
}

const f = (x) => (Number.isFinite(x) ? x.toFixed(0) : '-');
console.log('\nworkload        thr  engine      wall ms   (first)   cpu ms   wall/native  cpu/native');
for (const { w, by } of results.values()) {
  const nat = by.native;
  for (const engine of engines) {
    const b = by[engine];
    const ratio = nat && engine !== 'native' ? (b.ms / nat.ms).toFixed(2).padStart(11) : ''.padStart(11);
    const cratio = nat && engine !== 'native' && Number.isFinite(b.cpuMs) ? (b.cpuMs / nat.cpuMs).toFixed(2).padStart(11) : '';
    console.log(`${w.what.padEnd(15)} ${String(w.n).padStart(3)}  ${engine.padEnd(9)} ${f(b.ms).padStart(9)} ${`(${f(b.first)})`.padStart(9)} ${f(b.cpuMs).padStart(8)} ${ratio} ${cratio}`);
  }
}
if (pages.length) {
  const later = pages.slice(1).length ? pages.slice(1) : pages;
  const best = later.reduce((a, b) => (b.studyMs < a.studyMs ? b : a));
  console.log(`\nchromium, the page itself (index.html, fresh tab, ${best.workers} workers): study ${f(best.studyMs)} ms (first ${f(pages[0].studyMs)}), ` +
    `${f(best.studyCpuMs)} ms of calls on its workers; wasm ready ${f(best.wasmReadyMs)} ms, first plot ${f(best.firstPlotMs)} ms after the page's start`);
}
if (browser) {
  if (browser.errors.length) throw new Error(browser.errors.join('; '));
  await browser.close();
}
await Promise.all(Object.values(nodePools).map((p) => p.close()));
console.log(`# load average after: ${load()}`);
