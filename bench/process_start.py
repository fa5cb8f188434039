#!/usr/bin/env python3
# Whole-process time of csgray's small commands against openscad's on the same tiny .csg files
# (bench/README.md "Process start"). Wall and user+sys CPU, median of N runs, two csgray builds
# alternating in the same minutes. Usage:
#   bench/process_start.py BEFORE_CSGRAY AFTER_CSGRAY [examples/openscad] [runs]
import os, shutil, statistics, subprocess, sys, tempfile, time

before, after = sys.argv[1], sys.argv[2]
ex = sys.argv[3] if len(sys.argv) > 3 else "examples/openscad"
runs = int(sys.argv[4]) if len(sys.argv) > 4 else 21
tmp = tempfile.mkdtemp()

def timed(cmd, n):
    wall, cpu = [], []
    for _ in range(n):
        for f in os.listdir(tmp): os.remove(os.path.join(tmp, f))
        start = time.perf_counter()
        p = subprocess.Popen(["bash", "-c", "exec " + cmd], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        _, status, usage = os.wait4(p.pid, 0)
        wall.append(time.perf_counter() - start)
        cpu.append(usage.ru_utime + usage.ru_stime)
        if status: return "rc=%d" % status
    return "%.1f / %.1f" % (1000 * statistics.median(wall), 1000 * statistics.median(cpu))

try:
    print("load average:", open("/proc/loadavg").read().strip())
    print("| command | before: wall / cpu ms | after: wall / cpu ms |\n|---|---:|---:|")
    for name, cmd in [("--version", "{b} --version"),
                      ("convert example011.csg x.stl", "{b} convert %s/example011.csg %s/x.stl" % (ex, tmp)),
                      ("convert example001.csg x.stl", "{b} convert %s/example001.csg %s/x.stl" % (ex, tmp)),
                      ("render example011.csg", "{b} render %s/example011.csg -o %s/x.png --size 64x48" % (ex, tmp))]:
        print("| `csgray %s` | %s | %s |" % (name, timed(cmd.format(b=before), runs), timed(cmd.format(b=after), runs)))
    if shutil.which("openscad"):
        for f in ["example011", "example001"]:
            print("| `openscad -o x.stl %s.csg` | %s | |" % (f, timed("openscad -o %s/x.stl %s/%s.csg" % (tmp, ex, f), 7)))
finally:
    shutil.rmtree(tmp)
