// The wasm build's square root as the instruction f64.sqrt (.ci/build-web.sh runs it on the
// module wasm-bindgen wrote with its names kept, before wasm-opt).
//
// Why: libm's sqrt (core/src/math.rs) is a software routine everywhere but where libm has an
// arch path; on x86_64 that path is the SSE2 instruction sqrtsd, on wasm32 it needs libm's
// nightly-only `unstable-intrinsics`. So the native CLI takes one instruction and the wasm build
// a Goldschmidt iteration with 128-bit products (__multi3, itself a call): measured at a third
// of the wasm study's time (docs/performance.md, "Browser").
//
// Bits: libm's sqrt is correctly rounded, and so is f64.sqrt (the WebAssembly spec: IEEE 754
// squareRoot, round to nearest) and sqrtsd: one result for every finite input, the one the
// native build already uses. web/test/node.test.mjs checks the patched module against the host
// CLI run for run and digest for digest.
//
// Usage: node .ci/wasm-sqrt.mjs IN.wasm OUT.wasm   (fails unless exactly one such function)
import { readFileSync, writeFileSync } from 'node:fs';
import binaryen from '../node_modules/binaryen/index.js';

const [input, output] = process.argv.slice(2);
if (!input || !output) throw new Error('usage: node .ci/wasm-sqrt.mjs IN.wasm OUT.wasm');

const module = binaryen.readBinary(readFileSync(input));
// The features rustc's wasm32 target and wasm-bindgen use, as given to wasm-opt
// (.ci/build-web.sh): nothing newer, so that node 20 and Chromium take the module as they did.
const F = binaryen.Features;
module.setFeatures(F.MVP | F.SignExt | F.MutableGlobals | F.BulkMemory | F.BulkMemoryOpt | F.NontrappingFPToInt | F.Multivalue | F.ReferenceTypes);
// libm::math::sqrt::sqrt, as wasm-bindgen writes it (demangled) or rustc (legacy mangling).
const NAME = /^(?:libm::math::sqrt::sqrt::h[0-9a-f]{16}|_ZN4libm4math4sqrt4sqrt17h[0-9a-f]{16}E)$/;
const found = [];
for (let i = 0; i < module.getNumFunctions(); i++) {
  const ref = module.getFunctionByIndex(i);
  const info = binaryen.getFunctionInfo(ref);
  if (NAME.test(info.name)) found.push({ ref, info });
}
if (found.length !== 1) {
  throw new Error(`wasm-sqrt: ${found.length} functions named libm::math::sqrt::sqrt in ${input} (names kept? wasm-bindgen --keep-debug), want 1`);
}
const [{ ref, info }] = found;
if (info.params !== binaryen.f64 || info.results !== binaryen.f64 || info.base) {
  throw new Error(`wasm-sqrt: ${info.name} is not an f64 -> f64 function with a body`);
}
binaryen.Function.setBody(ref, module.f64.sqrt(module.local.get(0, binaryen.f64)));
if (!module.validate()) throw new Error('wasm-sqrt: the patched module does not validate');
writeFileSync(output, module.emitBinary());
console.log(`   ${info.name}: body replaced by f64.sqrt`);
