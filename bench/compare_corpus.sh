#!/usr/bin/env bash
# The compare corpus: `csgray compare` over OpenSCAD's example models (the 3D ones; 2D-only
# examples are listed as such) and the FreeCAD fixtures, then a Markdown table of primitives,
# CGAL times, trace times and agreement per model, as in docs/compare_corpus.md.
#
#   bench/compare_corpus.sh [OUT_DIR] [RENDERERS]
#
# OUT_DIR (default build/compare-corpus) gets one report folder per model and table.md.
# TABLE_ONLY=1 rebuilds table.md from the reports already in OUT_DIR (after rerunning one model
# by hand, say). RENDERERS defaults to cpu,oracle,openscad,mesh plus gpu where a GL context can be made; for
# the FreeCAD fixtures openscad is left out (openscad cannot read them; csgray writes them as
# .csg first, so it would only re-check csgray's export). Needs csgray built (CSGRAY=path).
set -u
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
CSGRAY="${CSGRAY:-$ROOT/build/bin/csgray}"
OUT="${1:-$ROOT/build/compare-corpus}"
SIZE="${SIZE:-320x240}"
mkdir -p "$OUT"

if [ -n "${2:-}" ]; then
  RENDERERS="$2"
else
  RENDERERS="cpu,oracle,openscad"
  if "$CSGRAY" compare --help 2>/dev/null | grep -q mesh; then RENDERERS="$RENDERERS,mesh"; fi
  # gpu only where it actually runs (a GL 4.3 context: NVIDIA or Mesa llvmpipe).
  probe="$OUT/.gpu-probe"
  if "$CSGRAY" compare "$ROOT/examples/openscad/example001.csg" --renderers cpu,gpu --size 16x12 --report "$probe" >/dev/null 2>&1; then
    RENDERERS="$RENDERERS,gpu"
  fi
  rm -rf "$probe"
fi
echo "renderers: $RENDERERS" >&2

models=()
for f in /usr/share/openscad/examples/*/*.scad; do models+=("$f"); done
for f in "$ROOT"/tests/importers/freecad/fixtures/*.FCStd; do [ -e "$f" ] && models+=("$f"); done

[ -n "${TABLE_ONLY:-}" ] && models=()
[ -z "${TABLE_ONLY:-}" ] && : > "$OUT/runs.tsv"
for m in "${models[@]}"; do
  name="$(basename "$(dirname "$m")")-$(basename "${m%.*}")"
  r="$RENDERERS"
  case "$m" in *.FCStd) r="$(echo "$r" | sed 's/,openscad//; s/openscad,//')";; esac
  start=$(date +%s.%N)
  # Examples read their data files (import("example009.dxf"), ...) relative to their folder.
  # --skip-unavailable: a renderer that fails on one model (CGAL refusing a non-manifold union)
  # is listed in the table instead of hiding the other pairs.
  (cd "$(dirname "$m")" && timeout 1800 "$CSGRAY" compare "$m" --renderers "$r" --size "$SIZE" --skip-unavailable \
     --report "$OUT/$name") \
    > "$OUT/$name.log" 2>&1
  rc=$?
  end=$(date +%s.%N)
  printf '%s\t%s\t%s\t%s\n' "$name" "$m" "$rc" "$(echo "$end - $start" | bc)" >> "$OUT/runs.tsv"
  echo "$name: exit $rc" >&2
done

python3 - "$OUT" <<'PY'
import json, os, sys
out = sys.argv[1]
rows = {}
for l in open(os.path.join(out, "runs.tsv")):  # a later line for a model replaces an earlier one
    f = l.rstrip("\n").split("\t")
    rows[f[0]] = f
rows = list(rows.values())
def t(r, name, key):
    for x in r["renderers"]:
        if x["name"] == name: return "%.2f" % x[key]
    return "–"
lines = ["| model | primitives | openscad CGAL+export s | mesh CGAL s | cpu s | gpu s | oracle s | openscad-mesh trace s | agreement |",
         "|---|---:|---:|---:|---:|---:|---:|---:|---|"]
for name, path, rc, wall in rows:
    if rc in ("124", "137", "143"):
        lines.append("| %s | – | – | – | – | – | – | – | not finished: stopped after %.0f s |" % (name, float(wall)))
        continue
    rep = os.path.join(out, name, "report.json")
    log = open(os.path.join(out, name + ".log")).read().strip().splitlines()
    if rc in ("0", "1") and os.path.exists(rep):
        r = json.load(open(rep))
        good = sum(p["within_tolerance"] for p in r["pairs"])
        agree = "%d/%d pairs" % (good, len(r["pairs"]))
        bad = [p for p in r["pairs"] if not p["within_tolerance"]]
        if bad: agree += "; " + bad[0]["a"] + " vs " + bad[0]["b"] + ": " + bad[0]["violations"][0]
        for s in r.get("skipped", []): agree += "; skipped " + s.replace("|", "/")[:160]
        lines.append("| %s | %d | %s | %s | %s | %s | %s | %s | %s |" % (name, r["primitives"], t(r, "openscad", "prepare_seconds"),
                     t(r, "mesh", "prepare_seconds"), t(r, "cpu", "trace_seconds"), t(r, "gpu", "trace_seconds"),
                     t(r, "oracle", "trace_seconds"), t(r, "openscad", "trace_seconds"), agree))
    else:
        # The error is the last line that is neither a warning nor a progress line.
        why = next((l for l in reversed(log) if l.startswith("csgray:") and "warning:" not in l and " prepare " not in l
                    and "CGAL:" not in l), log[-1] if log else "no output")
        lines.append("| %s | – | – | – | – | – | – | – | not compared (exit %s): %s |" % (name, rc, why.replace("|", "/")[:160]))
open(os.path.join(out, "table.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
