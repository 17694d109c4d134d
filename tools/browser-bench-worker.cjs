// One node worker of tools/browser-bench.mjs: the page's wasm package (nodejs target), answering
// {op: 'run', arg: scenario JSON} with {ok, value: digest} ({op: 'study', arg: contact}: the
// summary's digests, joined) or {ok: false, error}.
const { parentPort, workerData } = require('node:worker_threads');
const path = require('node:path');

const errant = require(path.join(workerData.pkg, 'errant_wasm.js'));
parentPort.on('message', ({ op, arg }) => {
  try {
    let value;
    if (op === 'run') value = errant.run(arg).digest;
    else if (op === 'study') value = errant.studySummary(arg).runs.map((r) => r.digest).join(',');
    else throw new Error(`no operation ${op}`);
    parentPort.postMessage({ ok: true, value });
  } catch (e) {
    parentPort.postMessage({ ok: false, error: String(e && e.message) });
  }
});
parentPort.postMessage('ready');
