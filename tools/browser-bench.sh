#!/usr/bin/env bash
# The browser against native, the same runs beside each other (tools/browser-bench.mjs says
# which; docs/performance.md, "Browser", has the figures): builds the release CLI and the page
# (.ci/build-web.sh; ERRANT_BENCH_BUILD=0 skips both), installs Debian's chromium if missing,
# serves web/ on the loopback and runs the comparison.
#
# Usage: tools/browser-bench.sh
#   ERRANT_BENCH_ROUNDS=3 ERRANT_BENCH_THREADS=1,2 ERRANT_BENCH_ENGINES=native,node,chromium ERRANT_BENCH_PAGE=1
#   ERRANT_BENCH_JS_FLAGS=--no-liftoff   (V8 flags for node and Chromium: the tier-up's part)
# Not part of `make test`: timings are figures for the note, never a test.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${ERRANT_BENCH_BUILD:-1}" = 1 ]; then
  .ci/build-web.sh >/dev/null
  cargo build --quiet --release -p errant-cli --bin errant
fi
export ERRANT_CLI=target/release/errant ERRANT_PKG_NODE=target/web/pkg-node

if [ ! -x /usr/bin/chromium ]; then
  echo "== installing Debian's chromium"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq chromium >/dev/null
fi

mkdir -p target/web
. .ci/serve-web.sh
serve_web target/web/bench-http.log

echo "== $(nproc) cores; $(cat /proc/cpuinfo | awk -F': ' '/model name/ { print $2; exit }'); node $(node --version); $(/usr/bin/chromium --version 2>/dev/null)"
node tools/browser-bench.mjs
