#!/usr/bin/env bash
# Instruction-count profile of the step (docs/performance.md): the default scenario under full
# contact and read the paper's way, split by part (tools/callgrind_parts.py), and the flops of
# one derivative from the machine code (tools/flops.py). Needs valgrind and objdump.
# Usage: tools/profile.sh [OUTDIR]      (default target/profile)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-target/profile}
mkdir -p "$out"
cargo build --quiet --release -p errant-benches --example profile --features profile
bin=target/release/examples/profile
for contact in paper full; do
  line=$("$bin" run "$contact")
  steps=$(echo "$line" | sed -n 's/.* steps \([0-9]*\) .*/\1/p')
  echo "run $contact: $line"
  valgrind --tool=callgrind --callgrind-out-file="$out/run_$contact.out" "$bin" run "$contact" \
    >/dev/null 2>&1
  python3 tools/callgrind_parts.py "$out/run_$contact.out" "$steps"
done
for n in 10000 20000; do
  valgrind --tool=callgrind --dump-instr=yes --compress-pos=no --compress-strings=no \
    --callgrind-out-file="$out/derivative_$n.out" "$bin" derivative "$n" >/dev/null 2>&1
done
echo "one derivative (profile derivative 20000 less 10000):"
python3 tools/flops.py "$PWD/$bin" "$out/derivative_10000.out" 10000 "$out/derivative_20000.out" 20000
