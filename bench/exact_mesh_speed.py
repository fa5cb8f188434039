#!/usr/bin/env python3
"""Exact meshes, csgray against OpenSCAD 2021.01 (issue 19): per OpenSCAD 3D example,

    bench/exact_mesh_speed.py [--csgray PATH] [--only SUBSTRING ...] [--timeout S] [--no-agree]
                              [--out FILE.md] [--jsonl FILE]

one process at a time, each under nice -n 10, wall time (time.monotonic) of the whole process:
  openscad  openscad -o x.stl MODEL.scad (CGAL's Nef polyhedra; stopped after --timeout)
  convert   csgray convert x.csg c.stl --fidelity faceted, x.csg being openscad's own export of the
            model (not timed) and the cache folder empty (a fresh CSGRAY_CACHE_DIR per model);
            faceted: OpenSCAD's polygons, the very solid openscad's STL holds
  again     the same convert again with that cache: served from the on-disk mesh cache
            ("mesh read from the cache" on stderr)
  agree     csgray compare x.csg --renderers mesh,openscad (the CGAL mesh, read from the same
            cache, against openscad's STL ray-cast by Embree; compare's own tolerances)
  silent    the longest gap between two stderr lines of the cold convert (the heartbeat's promise:
            at most 2 s)
Models whose STL export says "not a 3D object" or "top level object is empty" are listed under
the table. Writes FILE.md (default bench/exact_mesh_speed.md) and the rows as JSON lines.
"""
import argparse
import glob
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = "/usr/share/openscad/examples"
NICE = ["nice", "-n", "10"]


def timed(cmd, cwd, env=None, timeout=None):
    """(seconds, returncode or 'timeout', stdout, stderr, longest gap between stderr lines)."""
    start = time.monotonic()
    p = subprocess.Popen(NICE + cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         errors="replace")
    err, gap, last = [], [0.0], [start]

    def read_err():
        for line in p.stderr:
            now = time.monotonic()
            gap[0] = max(gap[0], now - last[0])
            last[0] = now
            err.append(line)
    t = threading.Thread(target=read_err)
    t.start()
    try:
        out = p.stdout.read()
        p.wait(timeout=timeout)
        rc = p.returncode
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait()
        rc = "timeout"
        out = ""
    t.join()
    end = time.monotonic()
    gap[0] = max(gap[0], end - last[0])
    return end - start, rc, out, "".join(err), gap[0]


def first_error(stderr):
    for line in stderr.splitlines():
        if "ERROR" in line or "error" in line:
            return line.strip()[:160]
    lines = [l for l in stderr.splitlines() if l.strip()]
    return lines[-1].strip()[:160] if lines else ""


def run_model(path, a):
    name = os.path.relpath(path, EXAMPLES)
    r = {"model": name}
    work = tempfile.mkdtemp(prefix="exact-mesh-")
    cwd = os.path.dirname(path)
    env = dict(os.environ)
    env["HOME"] = os.path.join(work, "home")
    os.makedirs(env["HOME"])
    env["XDG_CACHE_HOME"] = os.path.join(env["HOME"], ".cache")
    env["CSGRAY_CACHE_DIR"] = os.path.join(work, "cache")
    # The .csg's relative paths (import, surface) resolve against its own folder: the model's
    # files are linked beside it.
    for f in os.listdir(cwd):
        # Never a name this script writes (the examples' own Old/x.csg): a write would go through the link.
        if f not in ("x.csg", "o.stl", "c.stl", "home", "cache", "report") and not os.path.exists(os.path.join(work, f)):
            os.symlink(os.path.join(cwd, f), os.path.join(work, f))
    try:
        csg = os.path.join(work, "x.csg")
        s, rc, _, err, _ = timed(["openscad", "-o", csg, path], cwd, env)
        if rc != 0:
            r["error"] = "csg export: " + first_error(err)
            return r
        s, rc, _, err, _ = timed(["openscad", "-o", os.path.join(work, "o.stl"), path], cwd, env, a.timeout)
        r["two_d"] = "not a 3D object" in err
        r["empty"] = "top level object is empty" in err
        if r["two_d"] or r["empty"]:
            return r
        r["openscad_s"] = s if rc == 0 else None
        r["openscad_status"] = "ok" if rc == 0 else str(rc)
        cmd = [a.csgray, "convert", csg, os.path.join(work, "c.stl"), "--fidelity", "faceted"]
        s, rc, _, err, gap = timed(cmd, cwd, env, a.timeout)
        r["convert_s"] = s if rc == 0 else None
        r["convert_status"] = "ok" if rc == 0 else "%s: %s" % (rc, first_error(err))
        r["silent_s"] = gap
        r["progress_lines"] = sum(1 for l in err.splitlines() if "CGAL:" in l)
        r["warnings"] = [l.strip()[:200] for l in err.splitlines() if "warning" in l][:3]
        if rc != 0:
            return r
        os.remove(os.path.join(work, "c.stl"))
        s, rc, _, err, _ = timed(cmd, cwd, env, a.timeout)
        r["again_s"] = s if rc == 0 else None
        r["again_cached"] = "mesh read from the cache" in err
        if not a.no_agree and r["openscad_s"] is not None:
            rep = os.path.join(work, "report")
            s, rc, out, err, _ = timed([a.csgray, "compare", csg, "--renderers", "mesh,openscad", "--size", "320x240",
                                        "--report", rep, "--openscad-timeout", str(int(a.timeout))], cwd, env, 3 * a.timeout)
            r["compare_mesh_cached"] = "mesh read from the cache" in err
            try:
                j = json.load(open(os.path.join(rep, "report.json")))
                p = j["pairs"][0]
                r["agree"] = "yes" if p["within_tolerance"] else "no: " + "; ".join(p["violations"])[:200]
            except (OSError, ValueError, KeyError, IndexError):
                r["agree"] = "compare failed (%s): %s" % (rc, first_error(err))
        return r
    finally:
        shutil.rmtree(work, ignore_errors=True)


def fmt(x, digits=2):
    return "–" if x is None else "%.*f" % (digits, x)


def table(rows, a):
    shown = [r for r in rows if not r.get("two_d") and not r.get("empty") and "error" not in r]
    out = ["| model | openscad -o x.stl s | csgray convert s | openscad / csgray | again (cache) s | longest silence s | agrees with openscad's STL |",
           "|---|---:|---:|---:|---:|---:|---|"]
    ratios = []
    for r in shown:
        o, c = r.get("openscad_s"), r.get("convert_s")
        ratio = o / c if o and c else None
        if ratio:
            ratios.append(ratio)
        again = fmt(r.get("again_s")) + ("" if r.get("again_cached") else " (not cached)") if r.get("again_s") else "–"
        agree = r.get("agree") or "–"
        if r.get("agree") and not r.get("compare_mesh_cached"):
            agree += " (mesh not from the cache)"
        out.append("| %s | %s | %s | %s | %s | %s | %s |" % (
            r["model"], fmt(o) if o else r.get("openscad_status", "–"), fmt(c) if c else r.get("convert_status", "–"),
            fmt(ratio) if ratio else "–", again, fmt(r.get("silent_s"), 1), agree))
    if ratios:
        g = math.exp(sum(math.log(x) for x in ratios) / len(ratios))
        out.append("")
        out.append("Geometric mean of openscad / csgray over %d models: **%.2fx**; csgray slower on: %s." % (
            len(ratios), g, ", ".join(r["model"] for r in shown if r.get("openscad_s") and r.get("convert_s")
                                      and r["convert_s"] > r["openscad_s"]) or "none"))
    skipped = [r["model"] for r in rows if r.get("two_d") or r.get("empty")]
    if skipped:
        out.append("")
        out.append("2D-only or empty (not in the table): " + ", ".join(skipped) + ".")
    failed = [r["model"] + " (" + r["error"] + ")" for r in rows if "error" in r]
    if failed:
        out.append("")
        out.append("Not measured: " + "; ".join(failed) + ".")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csgray", default=os.path.join(ROOT, "build", "bin", "csgray"))
    ap.add_argument("--only", nargs="*", default=[])
    ap.add_argument("--timeout", type=float, default=1200)
    ap.add_argument("--no-agree", action="store_true")
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "exact_mesh_speed.md"))
    ap.add_argument("--jsonl", default=os.path.join(ROOT, "bench", "exact_mesh_speed.jsonl"))
    ap.add_argument("--merge", action="store_true",
                    help="keep the rows of --jsonl for the models not run this time (a rerun of --only models)")
    a = ap.parse_args()
    paths = sorted(glob.glob(os.path.join(EXAMPLES, "*", "*.scad")))
    if a.only:
        paths = [p for p in paths if any(s in p for s in a.only)]
    kept = {}
    if a.merge and os.path.exists(a.jsonl):
        for line in open(a.jsonl):
            r = json.loads(line)
            kept[r["model"]] = r
    done = {}
    for p in paths:
        r = run_model(p, a)
        r["csgray"] = a.csgray
        done[r["model"]] = r
        print(json.dumps(r), file=sys.stderr, flush=True)
    kept.update(done)
    rows = [kept[k] for k in sorted(kept)]
    with open(a.jsonl, "w") as log:
        for r in rows:
            log.write(json.dumps(r) + "\n")
    text = table(rows, a)
    with open(a.out, "w") as f:
        f.write("# Exact meshes: csgray convert against openscad -o x.stl\n\n")
        f.write("Written by bench/exact_mesh_speed.py (see its docstring for what each column measures); "
                "%s, 2 cores shared with other jobs (loaded machine: times carry that noise).\n\n" % time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()))
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
