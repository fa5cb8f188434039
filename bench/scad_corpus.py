#!/usr/bin/env python3
"""The .scad corpus bench (issue 16): per model, openscad's own times beside csgray's.

    bench/scad_corpus.py [--csgray PATH] [--out DIR] [--only SUBSTRING ...] [--heavy]
                         [--stl-timeout S] [--agree-max-stl S] [--no-agree] [--table-only] [--resume]

Models: OpenSCAD's examples (/usr/share/openscad/examples/*/*.scad; the 2D-only and empty ones are
listed under the table, not in it) and the public corpus tests/corpus/scad/MODELS.txt (library files are
not models; a model marked `heavy` there runs only with --heavy).

Per model, one process at a time (the machine's cores are shared; every command runs under
nice -n 10), wall time by time.monotonic around the whole process:
  csg       openscad -o x.csg MODEL
  preview   xvfb-run -a openscad --preview -o x.png --imgsize 640,480 MODEL (includes xvfb-run's
            own start, measured once as `xvfb-run -a true` and printed under the table)
  CGAL      openscad -o x.stl MODEL, stopped after --stl-timeout seconds ("timeout")
  cold      csgray render MODEL -o x.png --size 640x480 --stats with empty caches (a fresh HOME,
            XDG_CACHE_HOME and CSGRAY_CACHE_DIR per model)
  warm      a second load of the model inside one csgray process: csgray has no flag for that yet
            (render loads once; view reloads on change but is interactive), so the column says "–"
  trace ms  csgray render --stats "ms per frame" (the cold run's frame)
  subproc   openscad processes started by the cold run, counted by a wrapper given as --openscad
            (it logs one line per start, then execs the real openscad; the top-level .csg export
            counts as one). If csgray prints "N openscad subprocesses" on stderr, that N is shown
            after a slash.
  agreement csgray compare MODEL --renderers cpu,openscad (faceted: OpenSCAD's polygons on both
            sides; csgray's tolerances), run only when the CGAL export above finished within
            --agree-max-stl seconds, since compare runs openscad's CGAL export again.

Writes DIR/results.jsonl (one JSON object per model; a later line for a model replaces an earlier
one) and DIR/table.md, and prints the table. --table-only rebuilds the table from results.jsonl.
"""
import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORPUS = os.path.join(ROOT, "tests", "corpus", "scad")
EXAMPLES = "/usr/share/openscad/examples"
NICE = ["nice", "-n", "10"]
# The .csg nodes that cost csgray one more openscad process before issue 16 (and text/surface,
# which appear in the .csg as such).
OPS = ["hull", "minkowski", "linear_extrude", "rotate_extrude", "offset", "text", "import",
       "surface", "projection", "resize", "polygon", "polyhedron"]


def models(heavy):
    out = []
    for f in sorted(glob.glob(os.path.join(EXAMPLES, "*", "*.scad"))):
        out.append(("examples/" + os.path.relpath(f, EXAMPLES), f, False))
    listing = os.path.join(CORPUS, "MODELS.txt")
    for line in open(listing):
        line = line.split("#", 1)[0].split()
        if not line:
            continue
        if "heavy" in line[1:] and not heavy:
            continue
        out.append(("corpus/" + line[0], os.path.join(CORPUS, line[0]), "preview" in line[1:]))
    return out


def timed(cmd, cwd, env=None, timeout=None):
    """(seconds, returncode or 'timeout', stdout, stderr) of one whole process."""
    start = time.monotonic()
    try:
        p = subprocess.run(NICE + cmd, cwd=cwd, env=env, timeout=timeout, capture_output=True, text=True,
                           errors="replace")
        return time.monotonic() - start, p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired as e:
        # subprocess.run kills the direct child; nice execs openscad, so that is openscad itself.
        def text(b):
            return b.decode("utf-8", "replace") if isinstance(b, bytes) else (b or "")
        return time.monotonic() - start, "timeout", text(e.stdout), text(e.stderr)


def op_counts(csg_path):
    counts = {}
    try:
        text = open(csg_path, errors="replace").read()
    except OSError:
        return counts
    for op in OPS:
        n = len(re.findall(r"(?m)^\s*" + op + r"\(", text))
        if n:
            counts[op] = n
    return counts


def first_error(stderr):
    for line in stderr.splitlines():
        if "ERROR" in line or "error" in line:
            return line.strip()[:160]
    lines = [l for l in stderr.splitlines() if l.strip()]
    return lines[-1].strip()[:160] if lines else ""


def fresh_env(work, extra_path):
    env = dict(os.environ)
    home = os.path.join(work, "home")
    os.makedirs(home, exist_ok=True)
    env["HOME"] = home
    env["XDG_CACHE_HOME"] = os.path.join(home, ".cache")
    env["CSGRAY_CACHE_DIR"] = os.path.join(home, ".cache", "csgray")
    # Libraries are included as <BOSL2/std.scad> etc.: the corpus root is their library folder.
    env["OPENSCADPATH"] = extra_path
    return env


def counter_wrapper(work, real_openscad):
    log = os.path.join(work, "openscad-starts.log")
    path = os.path.join(work, "openscad-counted")
    with open(path, "w") as f:
        f.write("#!/bin/sh\necho started >> '%s'\nexec '%s' \"$@\"\n" % (log, real_openscad))
    os.chmod(path, 0o755)
    return path, log


def run_model(name, path, preview_only, a, real_openscad):
    work = tempfile.mkdtemp(prefix="scad-corpus-")
    cwd = os.path.dirname(path)
    r = {"model": name, "path": path}
    # NopSCADlib's tests draw only `if($preview)`: openscad's .csg export and preview see the
    # model, its STL export (CGAL) an empty one. With `preview` in MODELS.txt every command
    # gets -D $preview=true, so all of them show the same solid.
    defs = ["-D", "$preview=true"] if preview_only else []
    r["defines"] = defs[1:]
    try:
        env = fresh_env(work, CORPUS)
        s, rc, _, err = timed(["openscad"] + defs + ["-o", os.path.join(work, "x.csg"), path], cwd, env)
        r["csg_s"] = s if rc == 0 else None
        r["csg_error"] = None if rc == 0 else "%s: %s" % (rc, first_error(err))
        r["ops"] = op_counts(os.path.join(work, "x.csg"))

        s, rc, _, err = timed(["openscad"] + defs + ["-o", os.path.join(work, "x.stl"), path], cwd, env, a.stl_timeout)
        r["stl_s"] = s if rc == 0 else None
        r["stl_status"] = "ok" if rc == 0 else ("timeout" if rc == "timeout" else "error")
        r["stl_error"] = None if rc == 0 else ("stopped after %d s" % a.stl_timeout if rc == "timeout" else first_error(err))
        r["two_d"] = "not a 3D object" in err
        r["empty"] = "top level object is empty" in err
        if r["two_d"] or r["empty"]:
            return r

        s, rc, _, err = timed(["xvfb-run", "-a", "openscad"] + defs + ["--preview", "-o", os.path.join(work, "p.png"),
                               "--imgsize", "640,480", path], cwd, env, 600)
        r["preview_s"] = s if rc == 0 else None
        r["preview_error"] = None if rc == 0 else "%s: %s" % (rc, first_error(err))

        env = fresh_env(os.path.join(work, "cold"), CORPUS)
        wrapper, log = counter_wrapper(work, real_openscad)
        s, rc, out, err = timed([a.csgray, "render", path, "-o", os.path.join(work, "c.png"), "--size", "640x480",
                                 "--stats", "--openscad", wrapper] + defs, cwd, env, 1800)
        r["cold_s"] = s if rc == 0 else None
        r["cold_error"] = None if rc == 0 else "%s: %s" % (rc, first_error(err))
        m = re.search(r"ms per frame\s+([0-9.]+)", out)
        r["trace_ms"] = float(m.group(1)) if m else None
        m = re.search(r"primitives\s+(\d+)", out)
        r["primitives"] = int(m.group(1)) if m else None
        r["subprocesses"] = sum(1 for _ in open(log)) if os.path.exists(log) else 0
        m = re.search(r"(\d+) openscad subprocess", err)
        r["subprocesses_reported"] = int(m.group(1)) if m else None
        r["warm_s"] = None  # no in-process reload flag yet (see the docstring)

        r["agree"] = None
        if not a.no_agree and r["stl_s"] is not None and r["stl_s"] <= a.agree_max_stl and r["cold_s"] is not None:
            env = fresh_env(os.path.join(work, "cmp"), CORPUS)
            rep = os.path.join(work, "cmp", "report")
            s, rc, out, err = timed([a.csgray, "compare", path, "--renderers", "cpu,openscad", "--size", "320x240",
                                     "--report", rep] + defs, cwd, env, 1800)
            r["compare_s"] = s
            try:
                j = json.load(open(os.path.join(rep, "report.json")))
                p = j["pairs"][0]
                r["agree"] = "yes" if p["within_tolerance"] else "no: " + "; ".join(p["violations"])[:200]
                r["hits"] = [p["hits_a"], p["hits_b"]]
            except (OSError, ValueError, KeyError, IndexError):
                r["agree"] = "compare failed (%s): %s" % (rc, first_error(err))
        elif r["stl_s"] is not None and r["stl_s"] > a.agree_max_stl:
            r["agree_note"] = "skipped: CGAL took %.0f s" % r["stl_s"]
        return r
    finally:
        shutil.rmtree(work, ignore_errors=True)


def fmt(x, digits=2):
    return "–" if x is None else ("%.*f" % (digits, x))


def table(rows, xvfb_s):
    lines = ["| model | .csg nodes that spawn openscad | csg s | preview s | CGAL stl s | csgray cold s | warm s | "
             "trace ms | openscad subprocesses | agreement (cpu vs openscad mesh) |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---|"]
    two_d, empty, failures = [], [], []
    for r in rows:
        if r.get("two_d") or r.get("empty"):
            (two_d if r.get("two_d") else empty).append(r["model"])
            continue
        ops = ", ".join("%s %d" % (k, v) for k, v in sorted(r.get("ops", {}).items()) if k not in ("polygon", "polyhedron"))
        stl = fmt(r.get("stl_s")) if r.get("stl_status") == "ok" else r.get("stl_status", "–")
        cold = fmt(r.get("cold_s")) if r.get("cold_s") is not None else "failed"
        sub = str(r.get("subprocesses", "–"))
        if r.get("subprocesses_reported") is not None:
            sub += " / %d" % r["subprocesses_reported"]
        agree = r.get("agree") or r.get("agree_note") or "–"
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["model"] + (" (-D $preview=true)" if r.get("defines") else ""), ops or "none", fmt(r.get("csg_s")), fmt(r.get("preview_s")), stl, cold, fmt(r.get("warm_s")),
            fmt(r.get("trace_ms"), 1), sub, agree.replace("|", "/")))
        for k in ("csg_error", "preview_error", "stl_error", "cold_error"):
            if r.get(k):
                failures.append("- %s: %s: %s" % (r["model"], k.replace("_error", ""), r[k].replace("|", "/")))
    out = "\n".join(lines) + "\n"
    if xvfb_s is not None:
        out += "\n`xvfb-run -a true` alone: %.2f s (included in every preview time).\n" % xvfb_s
    if two_d:
        out += "\n2D-only (not in the table): " + ", ".join(two_d) + "\n"
    if empty:
        out += "\nNo geometry (echo/assert demos; not in the table): " + ", ".join(empty) + "\n"
    if failures:
        out += "\nFailures:\n" + "\n".join(failures) + "\n"
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--csgray", default=os.path.join(ROOT, "build", "bin", "csgray"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "scad-corpus"))
    ap.add_argument("--only", nargs="*", default=[], help="models whose name contains one of these")
    ap.add_argument("--heavy", action="store_true", help="also the models MODELS.txt marks heavy")
    ap.add_argument("--stl-timeout", type=int, default=120)
    ap.add_argument("--agree-max-stl", type=float, default=30.0,
                    help="compare (which reruns openscad's CGAL export) only when the export took at most this")
    ap.add_argument("--no-agree", action="store_true")
    ap.add_argument("--table-only", action="store_true")
    ap.add_argument("--resume", action="store_true", help="skip the models results.jsonl already has")
    a = ap.parse_args()
    a.csgray = os.path.abspath(a.csgray)
    os.makedirs(a.out, exist_ok=True)
    results = os.path.join(a.out, "results.jsonl")
    real_openscad = shutil.which("openscad")
    if not real_openscad:
        sys.exit("openscad is not on PATH")

    xvfb_s = None
    if not a.table_only:
        xvfb_s, _, _, _ = timed(["xvfb-run", "-a", "true"], ROOT)
        with open(os.path.join(a.out, "xvfb.json"), "w") as f:
            json.dump({"xvfb_s": xvfb_s}, f)
        done = set()
        if a.resume and os.path.exists(results):
            done = {json.loads(l)["model"] for l in open(results)}
        for name, path, preview_only in models(a.heavy):
            if a.only and not any(s in name for s in a.only):
                continue
            if name in done:
                continue
            start = time.monotonic()
            r = run_model(name, path, preview_only, a, real_openscad)
            with open(results, "a") as f:
                f.write(json.dumps(r) + "\n")
            print("%s: %.0f s" % (name, time.monotonic() - start), file=sys.stderr, flush=True)
    elif os.path.exists(os.path.join(a.out, "xvfb.json")):
        xvfb_s = json.load(open(os.path.join(a.out, "xvfb.json")))["xvfb_s"]

    rows = {}
    for line in open(results):
        r = json.loads(line)
        rows[r["model"]] = r
    text = table(list(rows.values()), xvfb_s)
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
