#!/usr/bin/env bash
# The studio's server side on a mesh with a Botsch08 selection (default: the 40k-vertex plane): a
# scripted drag of 240 moves, one every 16 ms, to the .def's translation, through arap_studio_client;
# prints the updates per second, the milliseconds of each update's rounds (median, 95th percentile),
# the time from the release to "converged", and the time from a brush stroke (a new control set)
# to its first update. Usage: [STUDIO_SETTINGS=JSON] benchmark/studio_drag.sh BUILD_DIR [MESH_STEM]
# (STUDIO_SETTINGS: the fields of a settings message, e.g. {"acceleration":"none"})
set -euo pipefail
build="$1"
stem="${2:-$(cd "$(dirname "$0")/.." && pwd)/data/botsch08/plane}"
work="$(mktemp -d)"
trap 'kill "$server" 2>/dev/null || true; rm -rf "$work"' EXIT
"$build/examples/arap_studio" "$stem.off" --port 0 --quiet --web-dir "$(dirname "$0")/../test/studio/web" \
  --out-dir "$work/out" > "$work/url" &
server=$!
while [ ! -s "$work/url" ]; do sleep 0.1; done
python3 - "$stem" "$work" <<'PY'
import json, os, sys
stem, work = sys.argv[1], sys.argv[2]
sel = [int(l) for l in open(stem + ".sel") if l.strip() and not l.startswith("#")]
d = [[float(x) for x in l.split()] for l in open(stem + ".def") if l.strip() and not l.startswith("#")]
roi = [v for v, s in enumerate(sel) if s >= 1]
controls = [v for v, s in enumerate(sel) if s == 2]
half = controls[: len(controls) // 2]
with open(work + "/script", "w") as f:
    f.write(json.dumps({"type": "hello"}) + "\n")
    settings = os.environ.get("STUDIO_SETTINGS")
    if settings:
        f.write(json.dumps(dict(json.loads(settings), type="settings")) + "\n")
    f.write(json.dumps({"type": "select", "mode": "roi", "vertices": roi}) + "\n")
    f.write(json.dumps({"type": "select", "mode": "control", "vertices": controls, "group": 0}) + "\n")
    f.write("wait converged\n")
    f.write("drag 0 %r %r %r 240 16\n" % (d[0][3], d[1][3], d[2][3]))
    f.write("bench %s/drag.json\n" % work)
    # A brush stroke: half the controls become free, which refactors.
    f.write("time " + json.dumps({"type": "select", "mode": "roi", "vertices": []}) + "\n")
    f.write("time " + json.dumps({"type": "select", "mode": "erase", "vertices": half[:1]}) + "\n")
PY
"$build/examples/arap_studio_client" "$(head -1 "$work/url")" --script "$work/script" > "$work/log"
cat "$work/drag.json"
grep '"time_ms"' "$work/log"
grep '"preprocess_ms"' "$work/log" | tail -1 | python3 -c 'import json,sys; s=json.loads(sys.stdin.read()); print("preprocess_ms", s["preprocess_ms"])'
