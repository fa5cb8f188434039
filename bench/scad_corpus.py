#!/usr/bin/env python3
"""The .scad corpus bench (issue 16): per model, openscad's own times beside csgray's.

    bench/scad_corpus.py [--csgray PATH] [--out DIR] [--only SUBSTRING ...] [--heavy]
                         [--stl-timeout S] [--stl-skip SUBSTRING ...] [--agree-max-stl S] [--no-agree]
                         [--table-only] [--resume]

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
  warm      csgray info MODEL --reload EDITED (fresh caches): MODEL is loaded, then EDITED, an
            edited version (one small statement added, as a user edits one module), in the same
            process, so the in-process cache serves the unchanged subtrees as the viewer's reload
            on save does. warm = the "reload EDITED: S s" line + the cold run's frame (trace ms);
            the reload's load time alone is kept too. EDITED is a temp file that `include`s the
            model by absolute path; where that changes what openscad sees (import/surface/dxf_dim
            paths resolve against the top-level file), MODEL and EDITED are both copies in one
            temp folder whose other files are symlinks to the model's folder. Either way the
            edited model's .csg export is checked to be the model's own .csg plus the added
            statement ("edit check").
  trace ms  csgray render --stats "ms per frame" (the cold run's frame)
  subproc   openscad processes started by the cold run, counted by a wrapper given as --openscad
            (it logs one line per start, then execs the real openscad; the top-level .csg export
            counts as one), beside csgray's own note "N subtree(s) that are not plain CSG: E
            evaluated by csgray, O by openscad (P process(es) run; the first for ...)": 1 + P
            should equal the wrapper's count.
  agreement csgray compare MODEL --renderers cpu,openscad (faceted: OpenSCAD's polygons on both
            sides; csgray's tolerances), run only when the CGAL export above finished within
            --agree-max-stl seconds, since compare runs openscad's CGAL export again.

--stl-skip leaves the CGAL export (and so the agreement) out for the models named: for the models
whose export is known to pass --stl-timeout, to keep a run short.

Writes DIR/results.jsonl (one JSON object per model; a later line for a model replaces an earlier
one) and DIR/table.md (the table, then a summary of issue 16's done-means points and
the models where one fails), and prints them. --table-only rebuilds the table from results.jsonl.
"""
import argparse
import glob
import json
import math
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


# The one edit: a small solid through an evaluated node (linear_extrude), so the reload evaluates
# one new subtree and takes every other one from the cache, as after a user's edit of one module.
EDIT = "\ntranslate([0, 0, -1]) linear_extrude(height = 0.5) square(0.5); // scad_corpus.py: the edit\n"

NOTE = re.compile(r"csgray: note: (.*?) \(exported \.csg\): (\d+) subtree\(s\) that are not plain CSG: (\d+) evaluated "
                  r"by csgray, (\d+) by openscad \((\d+) process\(es\) run(?:; the first for (.*))?\)\s*$", re.M)


def notes(stderr):
    """csgray's per-load notes: [{file, subtrees, csgray, openscad, processes, first}] in load order."""
    return [{"file": m.group(1), "subtrees": int(m.group(2)), "csgray": int(m.group(3)), "openscad": int(m.group(4)),
             "processes": int(m.group(5)), "first": m.group(6)} for m in NOTE.finditer(stderr)]


def edited_models(path, work, method):
    """(MODEL, EDITED) for `info MODEL --reload EDITED`, written under work, never beside the model."""
    d = os.path.join(work, "edit-" + method)
    os.makedirs(d, exist_ok=True)
    if method == "include":
        edited = os.path.join(d, "edited.scad")
        with open(edited, "w") as f:
            f.write("include <%s>\n%s" % (path, EDIT))
        return path, edited
    # Same folder as the model's own files (symlinked, so openscad's import timestamps are theirs):
    # relative import/surface/dxf paths resolve as beside the model, and both loads see one folder.
    src = os.path.dirname(path)
    for n in os.listdir(src):
        if os.path.isfile(os.path.join(src, n)):
            os.symlink(os.path.join(src, n), os.path.join(d, n))
    model = os.path.join(d, "unedited_" + os.path.basename(path))
    edited = os.path.join(d, "edited_" + os.path.basename(path))
    text = open(path, errors="replace").read()
    with open(model, "w") as f:
        f.write(text)
    with open(edited, "w") as f:
        f.write(text + EDIT)
    return model, edited


def edit_check(edited, cwd, env, defs, work, original_csg):
    """Whether openscad's .csg of the edited model is the original's plus the added statement."""
    out = os.path.join(work, "edited.csg")
    _, rc, _, _ = timed(["openscad"] + defs + ["-o", out, edited], cwd, env, 600)
    try:
        a, b = open(original_csg).read(), open(out).read()
    except OSError:
        return False
    return rc == 0 and b.startswith(a.rstrip("\n")) and "linear_extrude(height = 0.5" in b[len(a.rstrip("\n")):]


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
        r["two_d"] = "not a 3D object" in err
        r["empty"] = "top level object is empty" in err

        if any(x in name for x in a.stl_skip):
            r["stl_s"], r["stl_status"], r["stl_error"] = None, "not run", None
        else:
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
        n = notes(err)
        r["note"] = n[0] if n else None

        r["warm_s"] = r["reload_s"] = None
        if r["cold_s"] is not None:
            for method in ("include", "folder"):
                model, edited = edited_models(path, work, method)
                r["edit_method"] = method
                r["edit_check"] = edit_check(edited, cwd, env, defs, work, os.path.join(work, "x.csg"))
                if r["edit_check"]:
                    break
            env = fresh_env(os.path.join(work, "warm"), CORPUS)
            wrapper, log = counter_wrapper(os.path.join(work, "warm"), real_openscad)
            s, rc, out, err = timed([a.csgray, "info", model, "--reload", edited, "--openscad", wrapper] + defs,
                                    cwd, env, 1800)
            r["info_s"] = s
            m = re.search(r"(?m)^load: ([0-9.]+) s", out + err)
            r["info_load_s"] = float(m.group(1)) if m else None
            m = re.search(r"(?m)^reload .*: ([0-9.]+) s", out + err)
            r["reload_s"] = float(m.group(1)) if m else None
            r["info_subprocesses"] = sum(1 for _ in open(log)) if os.path.exists(log) else 0
            n = notes(err)
            r["reload_note"] = n[1] if len(n) > 1 else None
            if rc != 0 or r["reload_s"] is None:
                r["warm_error"] = "%s: %s" % (rc, first_error(err))
            elif r["trace_ms"] is not None:
                r["warm_s"] = r["reload_s"] + r["trace_ms"] / 1000.0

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
        elif r["stl_status"] == "not run":
            r["agree_note"] = "skipped: CGAL not run"
        return r
    finally:
        shutil.rmtree(work, ignore_errors=True)


def fmt(x, digits=2):
    return "–" if x is None else ("%.*f" % (digits, x))


def note_text(n):
    if not n:
        return "no note (plain CSG)"
    return "%d csgray, %d openscad" % (n["csgray"], n["openscad"])


def shown(rows):
    return [r for r in rows if not (r.get("two_d") or r.get("empty"))]


def table(rows, xvfb_s):
    lines = ["| model | .csg nodes that spawned openscad before | csg s | preview s | CGAL stl s | csgray cold s | "
             "warm s | reload load s | trace ms | openscad processes (wrapper / 1 + note's) | subtrees not plain CSG: "
             "evaluated by | agreement (cpu vs openscad mesh) |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---|"]
    two_d, empty, failures = [], [], []
    for r in rows:
        if r.get("two_d") or r.get("empty"):
            (two_d if r.get("two_d") else empty).append(r["model"])
            continue
        ops = ", ".join("%s %d" % (k, v) for k, v in sorted(r.get("ops", {}).items()) if k not in ("polygon", "polyhedron"))
        stl = fmt(r.get("stl_s")) if r.get("stl_status") == "ok" else r.get("stl_status", "–")
        cold = fmt(r.get("cold_s")) if r.get("cold_s") is not None else "failed"
        sub = str(r.get("subprocesses", "–"))
        n = r.get("note")
        sub += " / %d" % (1 + (n["processes"] if n else 0))
        warm = fmt(r.get("warm_s"))
        if r.get("warm_s") is not None and not r.get("edit_check"):
            warm += " (edit check failed)"
        agree = r.get("agree") or r.get("agree_note") or "–"
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["model"] + (" (-D $preview=true)" if r.get("defines") else ""), ops or "none", fmt(r.get("csg_s")),
            fmt(r.get("preview_s")), stl, cold, warm, fmt(r.get("reload_s"), 3), fmt(r.get("trace_ms"), 1), sub,
            note_text(n), agree.replace("|", "/")))
        for k in ("csg_error", "preview_error", "stl_error", "cold_error", "warm_error"):
            if r.get(k):
                failures.append("- %s: %s: %s" % (r["model"], k.replace("_error", ""), r[k].replace("|", "/")))
    out = "\n".join(lines) + "\n"
    if xvfb_s is not None:
        out += "\n`xvfb-run -a true` alone: %.2f s (included in every preview time).\n" % xvfb_s
    folder = [r["model"] for r in shown(rows) if r.get("edit_method") == "folder"]
    if folder:
        out += ("\nEdited by a copy in a temp folder beside symlinks to the model's files (an `include` changed what "
                "openscad reads): " + ", ".join(folder) + "\n")
    bad = [r["model"] for r in shown(rows) if r.get("warm_s") is not None and not r.get("edit_check")]
    if bad:
        out += "\nEdit check failed (the edited .csg is not the model's plus the edit): " + ", ".join(bad) + "\n"
    if two_d:
        out += "\n2D-only (not in the table): " + ", ".join(two_d) + "\n"
    if empty:
        out += "\nNo geometry (echo/assert demos; not in the table): " + ", ".join(empty) + "\n"
    if failures:
        out += "\nFailures:\n" + "\n".join(failures) + "\n"
    return out


def geomean(xs):
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else None


def median(xs):
    xs = sorted(xs)
    if not xs:
        return None
    k = len(xs) // 2
    return xs[k] if len(xs) % 2 else (xs[k - 1] + xs[k]) / 2


def why(r, reload=False):
    """What the row shows about where the time went."""
    n = r.get("reload_note") if reload else r.get("note")
    parts = []
    if n and n["openscad"]:
        parts.append("%d subtree(s) to openscad, %d process(es) run%s" % (
            n["openscad"], n["processes"], "; first: " + n["first"] if n.get("first") else ""))
    else:
        parts.append("no subtree to openscad")
    if reload:
        parts.append("reload %.3f s" % r["reload_s"])
    parts.append("trace %s ms" % fmt(r.get("trace_ms"), 1))
    parts.append("csg export %s s" % fmt(r.get("csg_s")))
    if not reload and None not in (r.get("cold_s"), r.get("csg_s"), r.get("trace_ms")):
        # What is neither openscad's export nor the frame: csgray's start, parse, evaluation, build.
        parts.append("cold − csg − trace %.2f s" % (r["cold_s"] - r["csg_s"] - r["trace_ms"] / 1000.0))
    return "; ".join(parts)


def summary(rows):
    """Issue 16's done-means points over the table's rows, and the models where one fails."""
    rows = shown(rows)
    both = [r for r in rows if r.get("cold_s") and r.get("preview_s")]
    faster = [r for r in both if r["cold_s"] < r["preview_s"]]
    over = [r for r in rows if r.get("cold_s") is not None and r.get("csg_s") is not None]
    warm = [r for r in rows if r.get("warm_s") and r.get("preview_s")]
    g = geomean([r["preview_s"] / r["cold_s"] for r in both])
    d = median([r["cold_s"] - r["csg_s"] for r in over])
    gw = geomean([r["preview_s"] / r["warm_s"] for r in warm])
    mw = min(warm, key=lambda r: r["preview_s"] / r["warm_s"]) if warm else None
    out = ["- csgray cold < openscad --preview on %d of %d models" % (len(faster), len(both)),
           "- geometric mean of preview / cold: %s" % fmt(g),
           "- median of (cold − csg export): %s s" % fmt(d),
           "- preview / warm: geometric mean %s, minimum %s (%s), over %d models" % (
               fmt(gw), fmt(mw["preview_s"] / mw["warm_s"]) if mw else "–", mw["model"] if mw else "–", len(warm))]
    fails = []
    for r in both:
        if r["cold_s"] >= r["preview_s"]:
            fails.append("- %s: cold %.2f s not faster than preview %.2f s (%s)" % (
                r["model"], r["cold_s"], r["preview_s"], why(r)))
    for r in over:
        if r["cold_s"] - r["csg_s"] > 0.3:
            fails.append("- %s: cold %.2f s is %.2f s above the csg export %.2f s (%s)" % (
                r["model"], r["cold_s"], r["cold_s"] - r["csg_s"], r["csg_s"], why(r)))
    for r in warm:
        if r["warm_s"] * 3 > r["preview_s"]:
            fails.append("- %s: warm %.2f s not 3x faster than preview %.2f s (%s)" % (
                r["model"], r["warm_s"], r["preview_s"], why(r, reload=True)))
    for r in rows:
        if (r.get("agree") or "").startswith("no"):
            fails.append("- %s: agreement %s (%s)" % (r["model"], r["agree"].replace("|", "/"), why(r)))
        elif (r.get("agree") or "").startswith("compare failed"):
            fails.append("- %s: %s" % (r["model"], r["agree"]))
    for r in rows:
        if r.get("cold_s") is None:
            fails.append("- %s: cold render failed: %s" % (r["model"], r.get("cold_error")))
        elif r.get("warm_error"):
            fails.append("- %s: no warm time: info --reload failed: %s (%s)" % (r["model"], r["warm_error"], why(r)))
    return ("Summary (issue 16's done-means points):\n\n" + "\n".join(out) +
            "\n\nWhere a point fails:\n\n" + ("\n".join(fails) if fails else "- none") + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--csgray", default=os.path.join(ROOT, "build", "bin", "csgray"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "scad-corpus"))
    ap.add_argument("--only", nargs="*", default=[], help="models whose name contains one of these")
    ap.add_argument("--heavy", action="store_true", help="also the models MODELS.txt marks heavy")
    ap.add_argument("--stl-timeout", type=int, default=120)
    ap.add_argument("--stl-skip", nargs="*", default=[],
                    help="models whose name contains one of these get no CGAL export (nor agreement)")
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
    text = table(list(rows.values()), xvfb_s) + "\n" + summary(list(rows.values()))
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
