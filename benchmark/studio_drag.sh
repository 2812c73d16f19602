#!/usr/bin/env bash
# The studio's server side on a mesh with a Botsch08 selection (default: the 40k-vertex plane): a
# scripted drag of 240 moves, one every 16 ms, to the .def's translation, through arap_studio_client;
# prints the updates per second, the milliseconds of each update's rounds (median, 95th percentile),
# the time from the release to "converged", and the time from a brush stroke (a new control set)
# to its first update. Usage: [STUDIO_SETTINGS=JSON] [STUDIO_KEEP=1] benchmark/studio_drag.sh BUILD_DIR [MESH_STEM]
# (STUDIO_SETTINGS: the fields of a settings message, e.g. {"acceleration":"none"}; STUDIO_KEEP: keep
# the work folder with the client's log, named on stderr)
set -euo pipefail
build="$1"
stem="${2:-$(cd "$(dirname "$0")/.." && pwd)/data/botsch08/plane}"
work="$(mktemp -d)"; [ -z "${STUDIO_KEEP:-}" ] || echo "work folder $work" >&2
trap 'kill "$server" 2>/dev/null || true; [ -n "${STUDIO_KEEP:-}" ] || rm -rf "$work"' EXIT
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
    # Each stroke from a settled shape, so that the time is of the stroke's own first update.
    f.write("time " + json.dumps({"type": "select", "mode": "roi", "vertices": []}) + "\n")
    f.write("wait converged\n")
    f.write("time " + json.dumps({"type": "select", "mode": "erase", "vertices": half[:1]}) + "\n")
PY
"$build/examples/arap_studio_client" "$(head -1 "$work/url")" --script "$work/script" > "$work/log"
cat "$work/drag.json"
# How the drag settled: the second run that ends (the first is the settle before the drag).
python3 - "$work/log" <<'PY'
import json, sys
ends = 0
for line in open(sys.argv[1]):
    try:
        m = json.loads(line)
    except ValueError:
        continue
    if m.get("type") == "status" and m.get("rounds", 0) > 0 and m.get("phase") in ("converged", "stopped", "failed"):
        ends += 1
        if ends == 2:
            print("settled:", json.dumps({k: m.get(k) for k in ("phase", "reason", "rounds", "total_rounds", "distance", "server_ms")}))
            break
PY
grep '"time_ms"' "$work/log"
grep '"preprocess_ms"' "$work/log" | tail -1 | python3 -c 'import json,sys; s=json.loads(sys.stdin.read()); print("preprocess_ms", s["preprocess_ms"])'
