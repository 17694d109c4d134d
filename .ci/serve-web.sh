# Sourced by .ci/web-test.sh and tools/browser-bench.sh: `serve_web LOG` serves web/ on a free
# loopback port for the rest of the calling script (a trap stops it on exit), waits until it
# answers, and exports its address as ERRANT_URL.
serve_web() {
  local log=$1 port
  port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()')
  python3 -m http.server --bind 127.0.0.1 --directory web "$port" >"$log" 2>&1 &
  server=$!
  trap 'kill "$server" 2>/dev/null || true' EXIT
  for _ in $(seq 50); do
    python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$port/')" 2>/dev/null && break
    sleep 0.1
  done
  export ERRANT_URL="http://127.0.0.1:$port/"
}
