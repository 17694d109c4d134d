// One simulator in a worker: the wasm module, answering {id, op, arg} with {id, ok, value, ms}
// or {id, ok: false, error: {message, field}}. Trajectories go back as transferred buffers.
import init, * as errant from '../pkg/errant_wasm.js';

const ready = init();

function transferables(value) {
  const out = [];
  const visit = (v) => {
    if (v instanceof Float64Array) out.push(v.buffer);
    else if (Array.isArray(v)) v.forEach(visit);
    else if (v && typeof v === 'object') Object.values(v).forEach(visit);
  };
  visit(value);
  return out;
}

const ops = {
  info: () => ({
    version: errant.version(),
    presets: errant.presets(),
    vehicleFields: errant.vehicleFields(),
    trajectoryFields: errant.trajectoryFields(),
    paper: errant.paperTables(),
    // The pipeline's study, when the adapter exports it (see engine.js).
    hasStudy: typeof errant.study === 'function',
  }),
  run: (json) => errant.run(json),
  median: (json) => errant.median(json),
  study: (json) => errant.study(json),
};

self.onmessage = async (event) => {
  const { id, op, arg } = event.data;
  try {
    await ready;
    const t0 = performance.now();
    const value = ops[op](arg);
    const ms = performance.now() - t0;
    self.postMessage({ id, ok: true, value, ms }, transferables(value));
  } catch (e) {
    self.postMessage({
      id,
      ok: false,
      error: { message: String(e && e.message !== undefined ? e.message : e), field: (e && e.field) || '' },
    });
  }
};
