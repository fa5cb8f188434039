# Run by freecadcmd from tests/exporters/freecad/freecad_roundtrip_test.cpp: opens each .FCStd named in
# $CSGRAY_FCSTD (os.pathsep-separated), recomputes it and writes, per file, which objects fail
# or hold an invalid shape and the volume of the top-level shapes, as JSON to $CSGRAY_RESULT.
#
# Two volumes: "gprop_volume" is Shape.Volume, OCCT's Gauss integration, which is off by up to
# ~1% on rational B-spline faces (a sheared cone after NURBS conversion; exact by construction);
# "volume" is that of FreeCAD's own tessellation of the shape at a chord error of 2e-3 of its box
# diagonal, which measures the geometry to ~0.2% (inscribed facets lose volume; finer costs seconds).
import json
import os
import time

import FreeCAD
import Mesh


def mesh_volume(shape):
    tolerance = max(shape.BoundBox.DiagonalLength, 1e-9) * 2e-3
    return Mesh.Mesh(shape.tessellate(tolerance)).Volume


results = []
for path in os.environ["CSGRAY_FCSTD"].split(os.pathsep):
    entry = {"file": path}
    try:
        start = time.time()
        doc = FreeCAD.openDocument(path)
        doc.recompute()
        entry["recompute_s"] = time.time() - start
        objects = doc.Objects
        entry["objects"] = len(objects)
        entry["types"] = sorted({o.TypeId for o in objects})
        entry["errors"] = [o.Name for o in objects if "Invalid" in o.State or "Error" in o.State or "Touched" in o.State]
        entry["invalid"] = [o.Name for o in objects if o.Shape.isNull() or not o.Shape.isValid()]
        tops = [o for o in objects if not o.InList]
        entry["tops"] = [o.Name for o in tops]
        solid = [o.Shape for o in tops if not o.Shape.isNull()]
        entry["gprop_volume"] = sum(s.Volume for s in solid)
        start = time.time()
        entry["volume"] = sum(mesh_volume(s) for s in solid)
        entry["tessellate_s"] = time.time() - start
        entry["labels"] = {o.Name: o.Label for o in objects}
        FreeCAD.closeDocument(doc.Name)
    except Exception as e:  # reported to the test, which fails with it
        entry["exception"] = repr(e)
    results.append(entry)

with open(os.environ["CSGRAY_RESULT"], "w") as f:
    json.dump(results, f, indent=1)
