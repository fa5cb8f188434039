#!/usr/bin/env python3
"""csgray against FreeCAD on .FCStd documents: whole-process `csgray render DOC -o x.png`, cold
(empty cache folder) and warm (the same folder again), beside freecadcmd opening the document
and tessellating every shape it would show at its view providers' tolerance
(bench/freecad_tessellate.py). Documents: what the installed FreeCAD ships
(find /usr/share/freecad -name '*.FCStd'), the importer's fixtures, and BRep-heavy ones made here
by freecadcmd (bench/make_freecad_speed_docs.py). Writes the table to bench/freecad_speed.md
(or --out) and prints it.

    bench/freecad_speed.py [--csgray build/bin/csgray] [--runs 3] [--out bench/freecad_speed.md]
                           [--docs docs/freecad_corpus.md] [--note TEXT] [--only SUBSTRING]

Each time is the best of --runs runs. One document at a time, never two programs at once.
"""
import argparse
import glob
import math
import os
import platform
import resource
import shutil
import subprocess
import sys
import tempfile
import time

HEADER = """# csgray against FreeCAD on .FCStd documents

Written by `bench/freecad_speed.py` (rerun it to refresh). Whole-process wall times, the best of
its runs: `csgray render DOC -o x.png` (800x600, cpu tracer) *cold* (an empty `CSGRAY_CACHE_DIR`)
and *warm* (the same folder again, the tessellations now on disk), beside `freecadcmd` opening the
document and tessellating every shape it would show with its view providers' parameters
(`bench/freecad_tessellate.py`: BRepMesh at Deviation 0.5 %, AngularDeflection 28.5 deg, through
`MeshPart.meshFromShape`, which makes the very call `ViewProviderPartExt` makes; csgray's BRep
triangle counts equal FreeCAD's where both are shown). csgray's time includes tracing the frame;
FreeCAD's includes no drawing at all. Documents csgray refuses are listed with its message and
left out of the means. CPU s is user + system time of the whole process tree (csgray's BRep
workers included): what the work costs, whatever else the machine was running. For the shipped
FEM documents the tessellation script shows nothing (their box is used by a visible FEM object,
which it takes for a consumer, so "0 / 0"): FreeCAD's time there is opening the document, with
its FEM workbench, while csgray's includes tessellating and drawing the box.
"""
FOOTER = """
Reading it: cold, csgray runs the very OCCT call FreeCAD makes, on the same shapes at the same
tolerance (the triangle counts agree), so the BRep work costs about the same CPU in both; csgray's
cold lead comes from a shorter start (freecadcmd spends about 0.25 s of CPU in the dynamic loader
and more in Python before it reads a byte) and from its workers running shapes side by side, which
needs free cores. Warm, the tessellations come from the disk cache and only the start, the read of
Document.xml and the frame remain. The goal of issue 17 (faster on every document, 2x in
geometric mean) is judged on wall time; a machine with idle cores is the fair place to rerun this.

Where csgray's cold time goes (perf record -g at 4 kHz and strace -f of `csgray render` on
gears, lofts, breps and primitives, December 2026):

- Start: about 40 ms of CPU in the dynamic loader (69 libraries, 54 000 symbol relocations,
  mostly OpenCASCADE's), 60 ms of wall on a quiet machine before main runs.
- Reading Document.xml and GuiDocument.xml and choosing the shapes: a few ms; the first BRep
  worker is forked about 6 ms after the archive is opened, each fork costs 1-2 ms. The pool's
  start is not where time goes.
- The BRep workers: OpenCASCADE alone, nearly all of it BRepMesh's Delaunay
  (NCollection_CellFilter / BRepMesh_CircleInspector) and malloc; parsing the text BRep (Strtod)
  and csgray's own welding and open-edge count are under 1 % each. glibc gave the heap top back
  after each wave of BRepMesh's allocations and grew it again (8 900 brk calls for gears, about a
  tenth of the workers' time with the page refaults): workers now keep their heap (`mallopt`).
  OCCT's own threads are now used only where cores would otherwise idle.
- Primitives csgray builds exactly still have their stored shape read and measured (the
  stale-shape warning), about 1.5 ms of worker CPU each (primitives.FCStd: 15 ms of 230 ms);
  FreeCAD reads every stored shape on open too. The read-ahead's scratch build of primitives
  does not show in the profile.
- After the workers: building the tree, flattening, the BVH and Embree's and TBB's start, about
  0.1 s of wall on lofts.
- The first frame, 800x600 (480 000 primary rays, csgray's default size, kept): 90-280 ms of
  CPU, the largest single item for the small documents (half of csgray's CPU there) and more
  than the tessellation for fillets (the mesh leaves' intersection in the CSG kernel alone is
  80 ms there); the PNG (zlib) 12-21 ms.
- Wasted work found and removed: a PartDesign body's Tip was read and tessellated beside the
  body, whose stored shape is the same (Drilling_1: two workers for one shape); a face-coloured
  object whose colours do not fit its faces was tessellated twice; what lies inside a hidden
  App::Part was read (visibility.FCStd's measured primitive, the only one among these documents).
  No other shape is read in vain in any of them.
"""
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def cpu_of_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def timed(cmd, env, timeout=600):
    """Wall seconds, exit code, output, and CPU seconds of the whole process tree (a program's
    own children count once it has waited for them, as csgray does for its BRep workers)."""
    cpu = cpu_of_children()
    start = time.perf_counter()
    try:
        p = subprocess.run(cmd, env=env, capture_output=True, text=True, errors="replace", timeout=timeout)
        rc, out = p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired:
        rc, out = 124, "timed out after %d s" % timeout
    return time.perf_counter() - start, rc, out, cpu_of_children() - cpu


def drop(path):
    if os.path.exists(path):
        os.remove(path)


def first_error(text):
    for line in text.splitlines():
        if line.startswith("csgray: ") and not line.startswith("csgray: OpenCASCADE") and "warning" not in line:
            return line[len("csgray: "):]
    return text.strip().splitlines()[-1] if text.strip() else "failed"


def brep_triangles(text):
    for line in text.splitlines():
        if line.startswith("csgray: OpenCASCADE: ") and " triangles, in " in line:
            return int(line.split(", ")[1].split()[0])
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csgray", default=os.path.join(ROOT, "build/bin/csgray"))
    ap.add_argument("--freecadcmd", default="freecadcmd")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--out", default=os.path.join(HERE, "freecad_speed.md"))
    ap.add_argument("--note", default="", help="what else ran on the machine at the time")
    ap.add_argument("--docs", default=os.path.join(ROOT, "docs/freecad_corpus.md"),
                    help="the document whose speed section gets the table too (empty: none)")
    ap.add_argument("--only", default="", help="only documents whose path contains this (a quick look; writes no table)")
    args = ap.parse_args()

    work = tempfile.mkdtemp(prefix="csgray-fcbench-")
    try:
        home = os.path.join(work, "home")
        docs_dir = os.path.join(work, "docs")
        os.makedirs(home)
        os.makedirs(docs_dir)
        env = dict(os.environ, HOME=home, CSGRAY_BENCH_DIR=docs_dir)
        _, rc, out, _ = timed([args.freecadcmd, os.path.join(HERE, "make_freecad_speed_docs.py")], env)
        if rc != 0 or "Exception" in out:
            sys.exit("making the bench documents failed:\n" + out[-2000:])
        docs = [("made here", p) for p in sorted(glob.glob(os.path.join(docs_dir, "*.FCStd")))]
        docs += [("fixture", p) for p in sorted(glob.glob(os.path.join(ROOT, "tests/importers/freecad/fixtures/*.FCStd")))]
        shipped = subprocess.run(["find", "/usr/share/freecad", "-name", "*.FCStd"], capture_output=True, text=True).stdout.split()
        docs += [("shipped", p) for p in sorted(shipped)]
        if args.only:
            docs = [d for d in docs if args.only in d[1]]
            args.out = args.docs = ""

        rows = []
        loads = [os.getloadavg()[0]]
        for kind, doc in docs:
            name = os.path.relpath(doc, "/usr/share/freecad/Mod") if kind == "shipped" else os.path.basename(doc)
            png = os.path.join(work, "x.png")
            cold = warm = fc = None
            cold_cpu = warm_cpu = fc_cpu = None
            c_rc = f_rc = 0
            c_out = f_out = ""
            for _ in range(args.runs):
                cache = os.path.join(work, "cache")
                shutil.rmtree(cache, ignore_errors=True)
                cenv = dict(os.environ, CSGRAY_CACHE_DIR=cache)
                # render refuses to replace an existing output without --force: a fresh file each run.
                drop(png)
                t, c_rc, c_out, c = timed([args.csgray, "render", doc, "-o", png], cenv)
                cold, cold_cpu = (t, c) if cold is None or t < cold else (cold, cold_cpu)
                drop(png)
                t, _, _, c = timed([args.csgray, "render", doc, "-o", png], cenv)
                warm, warm_cpu = (t, c) if warm is None or t < warm else (warm, warm_cpu)
                fenv = dict(os.environ, HOME=home, CSGRAY_BENCH_DOC=doc)
                t, f_rc, f_out, c = timed([args.freecadcmd, os.path.join(HERE, "freecad_tessellate.py")], fenv)
                fc, fc_cpu = (t, c) if fc is None or t < fc else (fc, fc_cpu)
            fc_line = [l for l in f_out.splitlines() if "CSGRAY_BENCH" in l]
            fc_ok = f_rc == 0 and bool(fc_line) and "Exception" not in f_out
            fc_stats = dict(kv.split("=") for kv in fc_line[-1].split("CSGRAY_BENCH", 1)[1].split()) if fc_line else {}
            rows.append({
                "kind": kind, "name": name, "cold": cold, "warm": warm, "freecad": fc,
                "cold_cpu": cold_cpu, "warm_cpu": warm_cpu, "freecad_cpu": fc_cpu,
                "csgray_ok": c_rc == 0, "csgray_error": "" if c_rc == 0 else first_error(c_out),
                "empty": c_rc == 0 and "the model is empty" in c_out,
                "freecad_ok": fc_ok, "freecad_shapes": fc_stats.get("shapes", "-"),
                "freecad_triangles": fc_stats.get("triangles", "-"), "csgray_triangles": brep_triangles(c_out),
            })
            loads.append(os.getloadavg()[0])
            print("%-60s cold %6.2f warm %6.2f freecad %6.2f %s" % (name, cold, warm, fc,
                                                                  "" if c_rc == 0 else rows[-1]["csgray_error"][:80]), flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)

    both = [r for r in rows if r["csgray_ok"] and r["freecad_ok"]]

    def gmean(xs):
        return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else float("nan")

    g_cold = gmean([r["freecad"] / r["cold"] for r in both])
    g_warm = gmean([r["freecad"] / r["warm"] for r in both])
    g_cpu = gmean([r["freecad_cpu"] / r["cold_cpu"] for r in both if r["cold_cpu"] > 0])
    solid = [r for r in both if not r["empty"]]
    g_cold_solid = gmean([r["freecad"] / r["cold"] for r in solid])
    g_warm_solid = gmean([r["freecad"] / r["warm"] for r in solid])
    cores = os.cpu_count()
    lines = [
        "| document | source | csgray cold s (CPU s) | csgray warm s (CPU s) | freecadcmd s (CPU s) | speed-up cold | speed-up warm | FreeCAD shapes / triangles | csgray |",
        "|---|---|---:|---:|---:|---:|---:|---:|---|",
    ]
    for r in rows:
        ok = r["csgray_ok"] and r["freecad_ok"]
        note = ("empty model (warned; an empty frame)" if r["empty"] else "renders") if r["csgray_ok"] else \
            "refused: " + r["csgray_error"].replace("|", "\\|")[:140]
        if r["csgray_ok"] and r["csgray_triangles"]:
            note += " (%d BRep triangles)" % r["csgray_triangles"]
        if not r["freecad_ok"]:
            note += "; freecadcmd cannot open it either" if not r["csgray_ok"] else "; freecadcmd failed"
        lines.append("| %s | %s | %.2f (%.2f) | %.2f (%.2f) | %.2f (%.2f) | %s | %s | %s / %s | %s |" % (
            r["name"], r["kind"], r["cold"], r["cold_cpu"], r["warm"], r["warm_cpu"], r["freecad"], r["freecad_cpu"],
            "%.1fx" % (r["freecad"] / r["cold"]) if ok else "-", "%.1fx" % (r["freecad"] / r["warm"]) if ok else "-",
            r["freecad_shapes"], r["freecad_triangles"], note))
    lines.append("")
    lines.append("Geometric mean speed-up (wall time) over the %d documents both programs read: **%.1fx cold, %.1fx warm**; "
                 "csgray faster on %d of %d cold, %d of %d warm. In CPU time, cold: %.1fx." % (
                     len(both), g_cold, g_warm, sum(1 for r in both if r["cold"] < r["freecad"]), len(both),
                     sum(1 for r in both if r["warm"] < r["freecad"]), len(both), g_cpu)
                 + " Over the %d of them csgray draws a solid of (leaving out the empty models): %.1fx cold, %.1fx warm; "
                 "the slowest ratio cold %.1fx (%s)." % (
                     len(solid), g_cold_solid, g_warm_solid, min(r["freecad"] / r["cold"] for r in solid),
                     min(solid, key=lambda r: r["freecad"] / r["cold"])["name"]))
    machine = "%s, %d hardware threads, Python %s; 1-minute load average %.1f to %.1f during the run (%.1f median); %s" % (
        platform.platform(), cores, platform.python_version(), min(loads), max(loads), sorted(loads)[len(loads) // 2],
        args.note or "nothing else noted")
    table = "\n".join(lines)
    print(table)
    print(machine)
    if args.out:
        with open(args.out, "w") as f:
            f.write(HEADER + "\n" + table + "\n\nMachine: " + machine + "\n" + FOOTER)
        print("written to " + args.out)
        if args.docs:
            write_docs_section(args.docs, table, machine)
            print("written to " + args.docs)


DOCS_BEGIN = "<!-- speed table: written by bench/freecad_speed.py, do not edit by hand -->"
DOCS_END = "<!-- end of speed table -->"


def write_docs_section(path, table, machine):
    """The same table in docs/freecad_corpus.md, between its markers (added at the end the first time)."""
    with open(path) as f:
        text = f.read()
    section = (DOCS_BEGIN + "\n## Load and first frame against FreeCAD\n\n"
               "`bench/freecad_speed.py` (bench/freecad_speed.md says how it measures): whole-process wall time of\n"
               "`csgray render DOC -o x.png` (800x600, cpu tracer), cold (empty cache) and warm, against freecadcmd\n"
               "opening the document and tessellating what it shows at its view providers' tolerance.\n\n"
               + table + "\n\nMachine: " + machine + "\n" + DOCS_END)
    if DOCS_BEGIN in text and DOCS_END in text:
        head, rest = text.split(DOCS_BEGIN, 1)
        text = head + section + rest.split(DOCS_END, 1)[1]
    else:
        text = text.rstrip("\n") + "\n\n" + section + "\n"
    with open(path, "w") as f:
        f.write(text)

if __name__ == "__main__":
    main()
