#!/usr/bin/env python3
"""Exact meshes, csgray against OpenSCAD 2021.01 (issue 19): per OpenSCAD 3D example,

    bench/exact_mesh_speed.py [--csgray PATH] [--only SUBSTRING ...] [--timeout S] [--no-agree]
                              [--out FILE.md] [--jsonl FILE] [--merge] [--corpus [--heavy] [--table-only]]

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

--corpus: the public .scad corpus of issue 16 instead (tests/corpus/scad/MODELS.txt, read by
bench/scad_corpus.py's models(); its `heavy` models only with --heavy), with scad_corpus.py's
conventions: every process gets OPENSCADPATH=tests/corpus/scad and fresh HOME/XDG_CACHE_HOME/
CSGRAY_CACHE_DIR (its fresh_env), and the models MODELS.txt marks `preview` get -D $preview=true on
every openscad run (the .csg export and the STL; the .csg then holds the previewed solid, so csgray
needs no -D). Differences from the example mode, both to keep one openscad CGAL run per model:
  csg       the .csg export is timed and listed (a corpus model's export costs seconds: BOSL2)
  openscad  openscad --export-format binstl -o o.stl MODEL.scad (binary, so that the very file can
            be compared; writing binary is no slower than ASCII)
  agree     compare's openscad renderer is given --openscad WRAPPER, a script that answers the
            export of x.csg by copying that o.stl (and runs the real openscad for anything else,
            e.g. a subtree csgray hands to openscad): csgray's mesh is compared with the STL of
            the timed run instead of a second CGAL run of minutes. Whether the copy was used is
            recorded (agree_stl_reused).
  load      os.getloadavg() before and after each row (the machine is shared)
The corpus rows go into the same --jsonl (names "corpus/..."; the example rows are kept as they
are) and into a section of FILE.md after the examples' table, replaced on each corpus run; with
--merge a corpus run keeps the corpus rows it does not rerun. The geometric mean over the examples
and the corpus together closes that section.
"""
import argparse
import glob
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = "/usr/share/openscad/examples"
NICE = ["nice", "-n", "10"]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scad_corpus  # noqa: E402  (the corpus list, its environment and its -D convention)

CORPUS_HEADING = "## The public .scad corpus (issue 16's MODELS.txt)"


def timed(cmd, cwd, env=None, timeout=None):
    """(seconds, returncode or 'timeout', stdout, stderr, longest gap between stderr lines)."""
    start = time.monotonic()
    # Its own process group, so that a stop after the timeout ends the openscad processes csgray
    # started too.
    p = subprocess.Popen(NICE + cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         errors="replace", start_new_session=True)
    err, out, gap, last = [], [], [0.0], [start]

    def read_err():
        for line in p.stderr:
            now = time.monotonic()
            gap[0] = max(gap[0], now - last[0])
            last[0] = now
            err.append(line)

    def read_out():
        out.append(p.stdout.read())
    # Both streams read beside the wait: a read in this thread would block until the process
    # exits, and the timeout would never fire.
    readers = [threading.Thread(target=read_err), threading.Thread(target=read_out)]
    for t in readers:
        t.start()
    try:
        p.wait(timeout=timeout)
        rc = p.returncode
    except subprocess.TimeoutExpired:
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        p.wait()
        rc = "timeout"
    for t in readers:
        t.join()
    end = time.monotonic()
    if rc == "timeout":
        end = start + timeout
    gap[0] = max(gap[0], end - last[0])
    return end - start, rc, "".join(out), "".join(err), gap[0]


def first_error(stderr, width=160):
    for line in stderr.splitlines():
        if "ERROR" in line or "error" in line:
            return line.strip()[:width]
    lines = [l for l in stderr.splitlines() if l.strip()]
    return lines[-1].strip()[:160] if lines else ""


def reuse_wrapper(work, csg, stl, real_openscad):
    """An openscad for compare: the export of csg is answered by copying stl (logged), the rest is the real one."""
    path, log = os.path.join(work, "openscad-reusing"), os.path.join(work, "reused.log")
    with open(path, "w") as f:
        f.write("#!/bin/sh\n"
                "last=; out=; prev=\n"
                "for x in \"$@\"; do [ \"$prev\" = -o ] && out=$x; prev=$x; last=$x; done\n"
                "if [ \"$last\" = '%s' ] && [ -n \"$out\" ]; then echo \"$out\" >> '%s'; exec cp '%s' \"$out\"; fi\n"
                "exec '%s' \"$@\"\n" % (csg, log, stl, real_openscad))
    os.chmod(path, 0o755)
    return path, log


def run_model(path, a, name=None, defs=(), corpus=False):
    """One row. corpus: scad_corpus.py's environment, defs on openscad's runs, a timed .csg export,
    a binary STL and compare against that very STL (see the docstring)."""
    r = {"model": name or os.path.relpath(path, EXAMPLES)}
    if corpus:
        r["defines"] = list(defs[1::2])
        r["load_before"] = os.getloadavg()[0]
        r["timeout_s"] = a.timeout
    work = tempfile.mkdtemp(prefix="exact-mesh-")
    cwd = os.path.dirname(path)
    if corpus:
        env = scad_corpus.fresh_env(work, scad_corpus.CORPUS)
    else:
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
        s, rc, _, err, _ = timed(["openscad"] + list(defs) + ["-o", csg, path], cwd, env, a.timeout if corpus else None)
        if rc != 0:
            r["error"] = "csg export: " + ("did not finish in %d s" % a.timeout if rc == "timeout" else first_error(err))
            return r
        if corpus:
            r["csg_s"] = s
        stl = os.path.join(work, "o.stl")
        fmt_args = ["--export-format", "binstl"] if corpus else []
        s, rc, _, err, _ = timed(["openscad"] + list(defs) + fmt_args + ["-o", stl, path], cwd, env, a.timeout)
        r["two_d"] = "not a 3D object" in err
        r["empty"] = "top level object is empty" in err
        if r["two_d"] or r["empty"]:
            return r
        r["openscad_s"] = s if rc == 0 else None
        r["openscad_status"] = "ok" if rc == 0 else (
            "did not finish in %d s" % a.timeout if rc == "timeout" and corpus else str(rc))
        if rc not in (0, "timeout"):
            r["openscad_error"] = first_error(err)
        cmd = [a.csgray, "convert", csg, os.path.join(work, "c.stl"), "--fidelity", "faceted"]
        s, rc, _, err, gap = timed(cmd, cwd, env, a.timeout)
        r["convert_s"] = s if rc == 0 else None
        r["convert_status"] = "ok" if rc == 0 else (
            "did not finish in %d s" % a.timeout if rc == "timeout" and corpus else "%s: %s" % (rc, first_error(err, 400 if corpus else 160)))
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
            extra, log = [], None
            if corpus:
                wrapper, log = reuse_wrapper(work, csg, stl, shutil.which("openscad"))
                extra = ["--openscad", wrapper]
            s, rc, out, err, _ = timed([a.csgray, "compare", csg, "--renderers", "mesh,openscad", "--size", "320x240",
                                        "--report", rep, "--openscad-timeout", str(int(a.timeout))] + extra,
                                       cwd, env, 3 * a.timeout)
            r["compare_mesh_cached"] = "mesh read from the cache" in err
            if log:
                r["agree_stl_reused"] = os.path.exists(log)
            try:
                j = json.load(open(os.path.join(rep, "report.json")))
                p = j["pairs"][0]
                r["agree"] = "yes" if p["within_tolerance"] else "no: " + "; ".join(p["violations"])[:200]
                # Which side has the pixels the other lacks: the first disagreement's clue.
                r["hits"] = [p.get("hits_a"), p.get("hits_b")]
            except (OSError, ValueError, KeyError, IndexError):
                r["agree"] = "compare failed (%s): %s" % (rc, first_error(err))
        return r
    finally:
        if corpus:
            r["load_after"] = os.getloadavg()[0]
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


def geomean(xs):
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else None


def ratio(r):
    o, c = r.get("openscad_s"), r.get("convert_s")
    return o / c if o and c else None


def corpus_table(rows, example_rows, a):
    """The corpus section's table and summary; example_rows only for the geometric mean over both."""
    shown = [r for r in rows if not r.get("two_d") and not r.get("empty") and "error" not in r]
    out = ["| model | openscad -o x.csg s | openscad -o x.stl s | csgray convert s | openscad / csgray | "
           "again (cache) s | longest silence s | agrees with openscad's STL | load average before / after |",
           "|---|---:|---:|---:|---:|---:|---:|---|---|"]
    for r in shown:
        o, c, q = r.get("openscad_s"), r.get("convert_s"), ratio(r)
        if q is None and o is None and c:
            q_text = "> %.2f" % (r.get("timeout_s", a.timeout) / c) if r.get("openscad_status", "").startswith("did not finish") else "–"
        else:
            q_text = fmt(q)
        again = fmt(r.get("again_s")) + ("" if r.get("again_cached") else " (not cached)") if r.get("again_s") else "–"
        agree = r.get("agree") or ("– (openscad gave no STL)" if o is None else "–")
        if r.get("agree") and not r.get("compare_mesh_cached"):
            agree += " (mesh not from the cache)"
        if r.get("agree") and r.get("agree_stl_reused") is False:
            agree += " (openscad's STL made again)"
        out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %.1f / %.1f |" % (
            r["model"][len("corpus/"):] + (" (-D $preview=true)" if r.get("defines") else ""), fmt(r.get("csg_s")),
            fmt(o) if o else r.get("openscad_status", "–"), fmt(c) if c else r.get("convert_status", "–").replace("|", "/"), q_text,
            again, fmt(r.get("silent_s"), 1), agree.replace("|", "/"), r.get("load_before", 0), r.get("load_after", 0)))
    qs = [ratio(r) for r in shown if ratio(r)]
    both = qs + [ratio(r) for r in example_rows if ratio(r)]
    slower = [r["model"] for r in shown if ratio(r) and ratio(r) < 1]
    out.append("")
    out.append("Geometric mean of openscad / csgray over the %d corpus models both finished: **%sx**; csgray slower on: %s." % (
        len(qs), fmt(geomean(qs)), ", ".join(slower) or "none"))
    out.append("")
    out.append("Over the OpenSCAD examples and the corpus together (%d models): **%sx**." % (len(both), fmt(geomean(both))))
    unfinished = [r["model"] for r in shown if r.get("openscad_s") is None or r.get("convert_s") is None]
    if unfinished:
        out.append("")
        out.append("Not in the means (one side gave no time): " + ", ".join(unfinished) + ".")
    disagree = [r["model"] + " (" + r["agree"] + ")" for r in shown if r.get("agree") and r["agree"] != "yes"]
    out.append("")
    out.append("Not agreeing with openscad's STL: " + ("; ".join(disagree) if disagree else "none") + ".")
    skipped = [r["model"] + (" (2D only)" if r.get("two_d") else " (empty)") for r in rows if r.get("two_d") or r.get("empty")]
    if skipped:
        out.append("")
        out.append("2D-only or empty (not in the table): " + ", ".join(skipped) + ".")
    failed = [r["model"] + " (" + r["error"] + ")" for r in rows if "error" in r]
    if failed:
        out.append("")
        out.append("Not measured: " + "; ".join(failed) + ".")
    return "\n".join(out) + "\n"


def is_corpus(r):
    return r["model"].startswith("corpus/")


def read_rows(path):
    rows = {}
    if os.path.exists(path):
        for line in open(path):
            r = json.loads(line)
            rows[r["model"]] = r
    return rows


def split_md(path):
    """(the examples' part, the corpus section or '') of an existing FILE.md."""
    if not os.path.exists(path):
        return "", ""
    text = open(path).read()
    k = text.find(CORPUS_HEADING)
    return (text, "") if k < 0 else (text[:k], text[k:])


def run_corpus(a):
    names = [(n, p, prev) for n, p, prev in scad_corpus.models(a.heavy) if n.startswith("corpus/")]
    if a.only:
        names = [m for m in names if any(s in m[0] for s in a.only)]
    rows = read_rows(a.jsonl)
    if a.table_only:
        names = []
    elif not a.merge:
        rows = {k: r for k, r in rows.items() if not is_corpus(r)}
    for n, p, prev in names:
        r = run_model(p, a, n, ["-D", "$preview=true"] if prev else [], corpus=True)
        r["csgray"] = a.csgray
        r["date"] = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
        rows[n] = r
        print(json.dumps(r), file=sys.stderr, flush=True)
        # Written after every model: a long run stopped halfway keeps its rows (--merge goes on).
        with open(a.jsonl, "w") as log:
            for k in sorted(rows):
                log.write(json.dumps(rows[k]) + "\n")
    corpus = [rows[k] for k in sorted(rows) if is_corpus(rows[k])]
    examples = [rows[k] for k in sorted(rows) if not is_corpus(rows[k])]
    loads = [x for r in corpus for x in (r.get("load_before"), r.get("load_after")) if x is not None]
    dates = sorted(r["date"] for r in corpus if r.get("date"))
    by_limit = {}
    for r in corpus:
        by_limit.setdefault(r.get("timeout_s", a.timeout), []).append(r["model"][len("corpus/"):])
    limits = sorted(by_limit, key=lambda t: -len(by_limit[t]))
    limit_text = "%d s" % limits[0] if limits else "–"
    if len(limits) > 1:
        limit_text += " (%s)" % "; ".join("%d s for %s" % (t, ", ".join(by_limit[t])) for t in limits[1:])
    head, _ = split_md(a.out)
    section = [CORPUS_HEADING, "",
               "Written by `bench/exact_mesh_speed.py --corpus` (its docstring says what each column measures), rows "
               "measured %s, one process at a time, empty caches, OPENSCADPATH=tests/corpus/scad; load "
               "average %s-%s (2 cores shared with other sessions: compare the ratios within a row). `heavy` models "
               "(MODELS.txt: BOSL2's fractal_tree) %s. openscad and csgray each stopped after %s."
               % ("%s to %s" % (dates[0], dates[-1]) if dates else "–", fmt(min(loads), 1) if loads else "–",
                  fmt(max(loads), 1) if loads else "–", "included" if a.heavy else "left out (--heavy includes them)",
                  limit_text), "",
               corpus_table(corpus, examples, a)]
    with open(a.out, "w") as f:
        f.write(head.rstrip("\n") + "\n\n" + "\n".join(section))
    print("\n".join(section))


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
    ap.add_argument("--corpus", action="store_true", help="the .scad corpus of tests/corpus/scad/MODELS.txt instead")
    ap.add_argument("--heavy", action="store_true", help="with --corpus: also the models MODELS.txt marks heavy")
    ap.add_argument("--table-only", action="store_true", help="with --corpus: rebuild the section from --jsonl, run nothing")
    a = ap.parse_args()
    a.csgray = os.path.abspath(a.csgray)
    if a.corpus:
        return run_corpus(a)
    paths = sorted(glob.glob(os.path.join(EXAMPLES, "*", "*.scad")))
    if a.only:
        paths = [p for p in paths if any(s in p for s in a.only)]
    # The corpus rows are --corpus's: kept whatever this run does.
    kept = {k: r for k, r in read_rows(a.jsonl).items() if a.merge or is_corpus(r)}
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
    text = table([r for r in rows if not is_corpus(r)], a)
    _, corpus_section = split_md(a.out)
    with open(a.out, "w") as f:
        f.write("# Exact meshes: csgray convert against openscad -o x.stl\n\n")
        f.write("Written by bench/exact_mesh_speed.py (see its docstring for what each column measures); "
                "%s, 2 cores shared with other jobs (loaded machine: times carry that noise).\n\n" % time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()))
        f.write(text)
        if corpus_section:
            f.write("\n" + corpus_section)
    print(text)


if __name__ == "__main__":
    main()
