// The simulator, as a pool of module workers (one wasm instance each), and the study on top.
//
// Every call returns a promise; a core error rejects with an Error whose `field` is the core's
// field path. Interactive runs jump the queue so that the page answers while the study runs.

/** An error from the core: message and field path, as the CLI's {"error", "field"}. */
export class ErrantError extends Error {
  constructor({ message, field }) {
    super(message);
    this.name = 'ErrantError';
    this.field = field || '';
  }
}

export class Engine {
  constructor(size) {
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
    }
  }

  /** Worker count: the cores the browser reports, 2 to 4. */
  static defaultSize() {
    const n = navigator.hardwareConcurrency || 2;
    return Math.max(2, Math.min(4, n));
  }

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

  async info() {
    return (await this.call('info')).value;
  }

  async run(scenario, options) {
    return this.call('run', JSON.stringify(scenario), options);
  }

  async median(scenario) {
    return (await this.call('median', JSON.stringify(scenario), { urgent: true })).value;
  }
}

/** A trajectory: the flat row-major Float64Array with named columns. */
export class Track {
  constructor(result) {
    this.fields = result.trajectory_fields;
    this.stride = result.trajectory_stride;
    this.data = result.trajectory;
    this.length = result.samples;
    this.cache = new Map();
  }

  has(name) {
    return this.fields.includes(name);
  }

  /** One column as a plain array (a copy, cached). Absent columns: `phase` reads as 0s. */
  col(name) {
    if (this.cache.has(name)) return this.cache.get(name);
    const j = this.fields.indexOf(name);
    const out = new Array(this.length);
    for (let i = 0; i < this.length; i++) out[i] = j < 0 ? 0 : this.data[i * this.stride + j];
    this.cache.set(name, out);
    return out;
  }

  /** Linear interpolation of column `name` at time t. */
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

/** The paper's 36 cases: every preset x slope x angle, 60 km/h, the paper's median. */
export function studyCases(info) {
  const cases = [];
  for (const preset of info.presets) {
    for (const slope of info.paper.slopes) {
      for (const angle of info.paper.angles_deg) {
        cases.push({
          preset: preset.name,
          slope,
          angle_deg: angle,
          scenario: {
            vehicle: { preset: preset.name },
            median: { slope },
            encroachment: { speed_kmh: info.paper.speed_kmh, angle_deg: angle },
          },
        });
      }
    }
  }
  return cases;
}

/** mean and (sample) standard deviation of the finite numbers of `xs`. */
export function meanStd(xs) {
  const v = xs.filter(Number.isFinite);
  if (v.length === 0) return { mean: null, std: null, n: 0 };
  const mean = v.reduce((a, b) => a + b, 0) / v.length;
  const std = v.length > 1 ? Math.sqrt(v.reduce((a, b) => a + (b - mean) ** 2, 0) / (v.length - 1)) : 0;
  return { mean, std, n: v.length };
}

/** The figures of a run (Table 1's and Table 2's): the result's `metrics`, `{}` if none. */
export function metricsOf(result) {
  return result.metrics || {};
}

/** Table 2 from the runs: per slope, mean and std over its runs of the max lateral displacement
 * (and, as `distance`, of the max distance from the barrier), as the core's study gives them. */
export function table2Of(runs, slopes) {
  return slopes.map((slope) => {
    const own = runs.filter((r) => r.slope === slope).map((r) => metricsOf(r.result));
    return {
      slope,
      ...meanStd(own.map((m) => m.max_lateral_displacement_m)),
      distance: meanStd(own.map((m) => m.max_distance_from_barrier_m)),
    };
  });
}

/**
 * The study: the adapter's `study()` when it exists (the pipeline's 36 runs and tables in one
 * call), else the 36 cases through `run()`, spread over the workers. Either way the result is
 * {runs: [{preset, slope, angle_deg, result, ms}], table2: [{slope, mean, std, n}], ms, cpuMs}.
 * `onRun` sees each run as it lands.
 */
export async function runStudy(engine, info, onRun = () => {}) {
  const t0 = performance.now();
  if (info.hasStudy) {
    const { value, ms } = await engine.call('study', '{}');
    const runs = (value.runs || []).map((r) => ({ ...r, ms: null }));
    runs.forEach(onRun);
    const table2 = value.table2 || table2Of(runs, info.paper.slopes);
    return { runs, table2, ms: performance.now() - t0, cpuMs: ms, native: value };
  }
  const cases = studyCases(info);
  const runs = await Promise.all(
    cases.map(async (c) => {
      const { value, ms } = await engine.run(c.scenario);
      const r = { preset: c.preset, slope: c.slope, angle_deg: c.angle_deg, result: value, ms };
      onRun(r);
      return r;
    }),
  );
  const cpuMs = runs.reduce((a, r) => a + r.ms, 0);
  return { runs, table2: table2Of(runs, info.paper.slopes), ms: performance.now() - t0, cpuMs };
}
