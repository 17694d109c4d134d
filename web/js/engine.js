// The simulator, as a pool of module workers (one wasm instance each), and the study on top.
//
// Every call returns a promise; a core error rejects with an Error whose `field` is the core's
// field path. Interactive runs jump the queue so that the page answers while the study runs.
import { need, MissingFieldError } from './data.js';

/** An error from the core: message and field path, as the CLI's {"error", "field"}. */
export class ErrantError extends Error {
  /** @param {{message: string, field: string}} error */
  constructor({ message, field }) {
    super(message);
    this.name = 'ErrantError';
    /** The core's field path (`median.slope`), `""` when it names none. */
    this.field = field;
  }
}

/** The wasm module's address, beside wasm-bindgen's glue (web/pkg). */
const WASM_URL = new URL('../pkg/errant_wasm_bg.wasm', import.meta.url);

/**
 * The simulator's module, fetched and compiled once (streaming where the server sends
 * application/wasm), for every worker: each instantiates it, and the engine's compiled code
 * (its optimised tier too) is shared between them.
 *
 * @returns {Promise<WebAssembly.Module>}
 */
async function compileModule() {
  if (typeof WebAssembly.compileStreaming === 'function') {
    try {
      return await WebAssembly.compileStreaming(fetch(WASM_URL));
    } catch {
      // A server that does not send application/wasm: compiled from the bytes below.
    }
  }
  const response = await fetch(WASM_URL);
  if (!response.ok) throw new Error(`${WASM_URL.pathname}: HTTP ${response.status}`);
  return WebAssembly.compile(await response.arrayBuffer());
}

export class Engine {
  /** @param {number} size  workers */
  constructor(size) {
    const module = compileModule();
    /** @type {{worker: Worker, busy: boolean, job?: any}[]} */
    this.workers = [];
    this.queue = [];
    this.pending = new Map();
    this.nextId = 1;
    for (let i = 0; i < size; i++) {
      const worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
      const slot = { worker, busy: false };
      worker.onmessage = (event) => this.settle(slot, event.data);
      worker.onerror = (event) => {
        event.preventDefault();
        this.fail(slot, new Error(`the simulator's worker failed: ${event.message || 'unknown error'}`));
      };
      this.workers.push(slot);
      module.then(
        (m) => worker.postMessage({ module: m }),
        (e) => worker.postMessage({ module: null, error: String(e && e.message ? e.message : e) }),
      );
    }
  }

  /** Worker count: the cores the browser reports, 2 to 4. */
  static defaultSize() {
    const n = navigator.hardwareConcurrency || 2;
    return Math.max(2, Math.min(4, n));
  }

  /**
   * One call of an adapter export on a free worker (`op`: see worker.js).
   *
   * @param {string} op
   * @param {string | {json: string, times: Float64Array}} [arg]
   * @param {{urgent?: boolean}} [options]
   * @returns {Promise<{value: any, ms: number}>}
   */
  call(op, arg, { urgent = false } = {}) {
    return new Promise((resolve, reject) => {
      const job = { id: this.nextId++, op, arg, resolve, reject };
      if (urgent) this.queue.unshift(job);
      else this.queue.push(job);
      this.pump();
    });
  }

  pump() {
    for (const slot of this.workers) {
      if (slot.busy || this.queue.length === 0) continue;
      const job = this.queue.shift();
      slot.busy = true;
      slot.job = job;
      slot.worker.postMessage({ id: job.id, op: job.op, arg: job.arg });
    }
  }

  settle(slot, message) {
    const job = slot.job;
    slot.busy = false;
    slot.job = null;
    if (job && job.id === message.id) {
      if (message.ok) job.resolve({ value: message.value, ms: message.ms });
      else job.reject(new ErrantError(message.error));
    }
    this.pump();
  }

  fail(slot, error) {
    const job = slot.job;
    slot.busy = false;
    slot.job = null;
    if (job) job.reject(error);
    this.pump();
  }

  /** @returns {Promise<import('./types.js').Info>} */
  async info() {
    return (await this.call('info')).value;
  }

  /**
   * @param {object} scenario
   * @param {{urgent?: boolean}} [options]
   * @returns {Promise<{value: import('./types.js').RunResult, ms: number}>}
   */
  async run(scenario, options) {
    return this.call('run', JSON.stringify(scenario), options);
  }

  /**
   * @param {object} scenario
   * @returns {Promise<import('./types.js').MedianProfile>}
   */
  async median(scenario) {
    return (await this.call('median', JSON.stringify(scenario), { urgent: true })).value;
  }

  /**
   * The driver's inputs of a scenario at the times `times` (a run's `t_s`), from the core's own
   * histories (`controlHistory`): the hand-wheel angle (deg) and the brake demand, each null
   * when the scenario has none.
   *
   * @param {object} scenario
   * @param {number[]} times
   * @returns {Promise<import('./types.js').ControlHistory>}
   */
  async controlHistory(scenario, times) {
    return (await this.call('controlHistory', /** @type {any} */ ({ json: JSON.stringify(scenario), times: Float64Array.from(times) }), { urgent: true })).value;
  }

  /**
   * The core's study summary (`studySummary`, as `errant study --json --contact <contact>`):
   * `full` (the default) or `paper`, the paper's reading.
   *
   * @param {string} contact
   * @returns {Promise<{value: import('./types.js').StudySummary, ms: number}>}
   */
  async studySummary(contact) {
    return this.call('studySummary', contact);
  }
}

/** A trajectory: the flat row-major Float64Array with named columns. */
export class Track {
  /** @param {import('./types.js').RunResult} result */
  constructor(result) {
    this.fields = need(result, 'trajectory_fields', 'run');
    this.stride = need(result, 'trajectory_stride', 'run');
    this.data = need(result, 'trajectory', 'run');
    this.length = need(result, 'samples', 'run');
    /** @type {Map<string, number[]>} */
    this.cache = new Map();
  }

  /**
   * One column as a plain array (a copy, cached); a column the adapter does not give throws.
   *
   * @param {string} name
   * @returns {number[]}
   */
  col(name) {
    const cached = this.cache.get(name);
    if (cached) return cached;
    const j = this.fields.indexOf(name);
    if (j < 0) throw new MissingFieldError(`run.trajectory_fields: ${name}`);
    const out = new Array(this.length);
    for (let i = 0; i < this.length; i++) out[i] = this.data[i * this.stride + j];
    this.cache.set(name, out);
    return out;
  }

  /**
   * Linear interpolation of column `name` at time t.
   *
   * @param {string} name
   * @param {number} t
   */
  at(name, t) {
    const ts = this.col('t_s');
    const v = this.col(name);
    if (this.length === 0) return NaN;
    if (t <= ts[0]) return v[0];
    if (t >= ts[this.length - 1]) return v[this.length - 1];
    let lo = 0;
    let hi = this.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (ts[mid] <= t) lo = mid;
      else hi = mid;
    }
    const f = ts[hi] === ts[lo] ? 0 : (t - ts[lo]) / (ts[hi] - ts[lo]);
    return v[lo] + f * (v[hi] - v[lo]);
  }
}

/**
 * @typedef {object} StudyRunOnPage  one of the study's runs as the page holds it
 * @property {string} preset      the case's vehicle
 * @property {number} slope
 * @property {number} angle_deg
 * @property {import('./types.js').RunResult} result   its `run()`
 * @property {number} ms          its time on a worker
 */

/**
 * The study: the core's 36 cases (`studyCases()`) through `run()` spread over the workers, for
 * the trajectories, and the core's summary (`studySummary()`), for Table 2, at the same time.
 * Each run's digest is checked against the summary's run of the same case: the page draws what
 * the core's study counted. `onRun` sees each run as it lands.
 *
 * @param {Engine} engine
 * @param {import('./types.js').Info} info
 * @param {(run: StudyRunOnPage) => void} [onRun]
 * @returns {Promise<{runs: StudyRunOnPage[], summary: import('./types.js').StudySummary, ms: number, cpuMs: number}>}
 */
export async function runStudy(engine, info, onRun = () => {}) {
  const t0 = performance.now();
  const cases = need(info, 'studyCases', 'info');
  const summaryCall = engine.studySummary('full');
  const runs = await Promise.all(
    cases.map(async (c, i) => {
      const at = `studyCases[${i}]`;
      const { value, ms } = await engine.run(need(c, 'scenario', at));
      const r = { preset: need(c, 'vehicle', at), slope: need(c, 'slope', at), angle_deg: need(c, 'angle_deg', at), result: value, ms };
      onRun(r);
      return r;
    }),
  );
  const { value: summary, ms: summaryMs } = await summaryCall;
  const counted = need(summary, 'runs', 'study');
  if (counted.length !== runs.length) throw new Error(`the core's study has ${counted.length} runs, the page ${runs.length}`);
  runs.forEach((r, i) => {
    const at = `study.runs[${i}]`;
    const same = need(counted[i], 'vehicle', at) === r.preset && need(counted[i], 'slope', at) === r.slope && need(counted[i], 'angle_deg', at) === r.angle_deg;
    if (!same || need(counted[i], 'digest', at) !== need(r.result, 'digest', 'run')) {
      throw new Error(`${at} (${r.preset}, 1:${r.slope}, ${r.angle_deg} deg) is not the page's run of that case`);
    }
  });
  const cpuMs = runs.reduce((a, r) => a + r.ms, summaryMs);
  return { runs, summary, ms: performance.now() - t0, cpuMs };
}
