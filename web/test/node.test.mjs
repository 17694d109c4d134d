// The wasm package under node (wasm-bindgen --target nodejs) against the host CLI: the same
// scenario gives the same result, number for number (bit for bit: both sides print shortest
// round-trip decimals, and JSON.parse restores the exact f64), the trajectory included.
//
// Run by .ci/web-test.sh, which builds both; alone:
//   ERRANT_PKG_NODE=target/web/pkg-node ERRANT_CLI=target/release/errant node --test web/test/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { execFileSync, spawnSync } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const pkg = path.resolve(root, process.env.ERRANT_PKG_NODE || 'target/web/pkg-node');
const cli = process.env.ERRANT_CLI ? path.resolve(root, process.env.ERRANT_CLI) : null;
const errant = createRequire(import.meta.url)(path.join(pkg, 'errant_wasm.js'));

/** `cargo errant <args>` with `input` on stdin: its stdout, parsed, and its exit status. */
function host(args, input = '') {
  const [cmd, argv] = cli ? [cli, args] : ['cargo', ['errant', ...args]];
  const r = spawnSync(cmd, argv, { cwd: root, input, encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.error) throw r.error;
  return { json: JSON.parse(r.stdout), status: r.status };
}

/** The wasm result in the CLI's shape: the flat trajectory back into columns. */
function asCli(result) {
  const { trajectory, trajectory_fields: fields, trajectory_stride: stride, samples, ...summary } = result;
  assert.equal(trajectory.length, samples * stride);
  const columns = {};
  fields.forEach((f, j) => {
    columns[f] = Array.from({ length: samples }, (_, i) => trajectory[i * stride + j]);
  });
  return { ...summary, trajectory: columns };
}

const SCENARIOS = {
  'the paper default (C-class, 1:6, 60 km/h, 10 deg, steering free)': {},
  'full-size pickup, 1:4, 5 deg': {
    vehicle: { preset: 'full_size_pickup' },
    median: { slope: 4 },
    encroachment: { speed_kmh: 60, angle_deg: 5 },
  },
  'D-class, 1:5 entry and 1:4 far slope, barrier off centre, 80 km/h, 15 deg, steering held': {
    vehicle: { preset: 'd_class_sedan' },
    median: { slope: 5, far_slope: 4, barrier_offset_m: -0.5 },
    encroachment: { speed_kmh: 80, angle_deg: 15 },
    controls: { steering: 'held' },
  },
};

for (const [name, scenario] of Object.entries(SCENARIOS)) {
  test(`run() equals the CLI: ${name}`, () => {
    const text = JSON.stringify(scenario);
    const ours = errant.run(text);
    const { json: theirs, status } = host(['run', '-'], text);
    assert.equal(status, 0);
    assert.ok(theirs.contact, 'the case reaches the barrier');
    // The contact figures first (the clearest message if they differ), then everything.
    for (const [k, v] of Object.entries(theirs.contact)) {
      assert.deepEqual(ours.contact[k], v, `contact.${k}`);
    }
    if ('digest' in theirs) assert.equal(ours.digest, theirs.digest, 'digest');
    assert.deepEqual(asCli(ours), theirs);
    assert.deepEqual(ours.trajectory_fields, Object.keys(theirs.trajectory));
  });
}

test('a bad value throws the core error with its field, as the CLI reports it', () => {
  const text = JSON.stringify({ median: { slope: 0.5 } });
  const { json: theirs, status } = host(['run', '-'], text);
  assert.equal(status, 2);
  assert.throws(() => errant.run(text), (e) => {
    assert.equal(e.message, theirs.error);
    assert.equal(e.field, theirs.field);
    assert.equal(e.field, 'median.slope');
    return true;
  });
  assert.throws(() => errant.run('{"median": {"slope": 4}, "nonsense": 1}'), { field: '' });
  assert.throws(() => errant.run('{"median": '), /invalid JSON/);
});

test('presets() equals `errant vehicles`', () => {
  assert.deepEqual(errant.presets(), host(['vehicles']).json);
});

test('median() spans the median from edge to edge, within its depth', () => {
  const m = errant.median(JSON.stringify({ median: { slope: 4 } }));
  const [entryEdge, entryToe, farToe, farEdge] = m.breaks_y_m;
  assert.deepEqual([entryEdge, farEdge], [11.43, -11.43]);
  assert.ok(entryToe > farToe);
  assert.equal(m.barrier_y_m, 0);
  for (let i = 1; i < m.profile.length; i += 2) assert.ok(m.profile[i] <= 0 && m.profile[i] >= -1.905);
});

test("the paper's 36 cases, timed under node", () => {
  const info = errant.paperTables();
  const t0 = performance.now();
  let n = 0;
  for (const p of errant.presets()) {
    for (const slope of info.slopes) {
      for (const angle of info.angles_deg) {
        errant.run(JSON.stringify({ vehicle: { preset: p.name }, median: { slope }, encroachment: { angle_deg: angle } }));
        n++;
      }
    }
  }
  const ms = performance.now() - t0;
  assert.equal(n, 36);
  console.log(`# 36 runs under node (wasm, one thread): ${ms.toFixed(0)} ms`);
});

test('studySummary() equals `errant study --json`, for each choice of contact points', () => {
  for (const points of ['wheels', 'first_wheel', 'body']) {
    const ours = errant.studySummary(points);
    const { json: theirs, status } = host(['study', '--json', '--contact-points', points]);
    assert.equal(status, 0);
    assert.equal(ours.runs.length, 36);
    assert.deepEqual(ours, theirs, points);
  }
  assert.throws(() => errant.studySummary('bumper'), (e) => e.field === 'post.contact_points');
});
