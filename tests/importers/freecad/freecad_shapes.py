# Run by freecadcmd from tests/importers/freecad/corpus_test.cpp: opens each .FCStd named in
# $CSGRAY_FCSTD (os.pathsep-separated), as stored (no recompute: FreeCAD shows what the file
# holds), and writes what FreeCAD shows, tessellated by FreeCAD, to $CSGRAY_OUT: per document
# <index>_<k>.stl (binary STL) for each shown solid, and one index.json with, per document, its
# STL files, the chord tolerance used, the shown objects and the types it holds.
#
# What shows, by FreeCAD's rules: every top-level object (no container) whose Visibility is true,
# with Part.getShape(), which follows links (other documents included), link arrays, App::Part
# and LinkGroup members (skipping hidden ones) and places everything; a DocumentObjectGroup is a
# folder whose members show by their own Visibility. Documents saved before FreeCAD 0.19 hold
# Visibility only in GuiDocument.xml, which freecadcmd does not read: it is read here.
import json
import os
import re
import zipfile

import FreeCAD
import Mesh
import Part


def gui_visibility(path):
    # {name: bool} for objects Document.xml stores no Visibility for, from GuiDocument.xml.
    with zipfile.ZipFile(path) as z:
        names = z.namelist()
        doc = z.read("Document.xml").decode("utf-8", "replace")
        gui = z.read("GuiDocument.xml").decode("utf-8", "replace") if "GuiDocument.xml" in names else ""
    data = doc[doc.find("<ObjectData"):]
    missing = set()
    for m in re.finditer(r'<Object name="([^"]+)"(.*?)</Object>', data, re.S):
        if '<Property name="Visibility"' not in m.group(2):
            missing.add(m.group(1))
    out = {}
    for m in re.finditer(r'<ViewProvider name="([^"]+)"(.*?)</ViewProvider>', gui, re.S):
        v = re.search(r'<Property name="Visibility"[^>]*>\s*<Bool value="(\w+)"', m.group(2))
        if v and m.group(1) in missing:
            out[m.group(1)] = v.group(1) == "true"
    return out


def in_container(o):
    if o.TypeId.startswith("App::LinkElement"):
        return True
    if o.getParentGeoFeatureGroup() is not None or o.getParentGroup() is not None:
        return True
    for p in o.InList:  # LinkGroup members and link array elements
        if o in (getattr(p, "ElementList", None) or []):
            return True
    return False


def shown_solids(doc, visible):
    solids, names = [], []

    def show(o):
        if o.isDerivedFrom("App::DocumentObjectGroup"):
            for c in o.Group:
                show(c)
            return
        if not visible(o):
            return
        try:
            shape = Part.getShape(o)
        except Exception:
            return
        if shape.isNull() or not shape.Solids:
            return
        names.append(o.Name)
        solids.extend(shape.Solids)

    for o in doc.Objects:
        if not in_container(o):
            show(o)
    return solids, names


results = []
out_dir = os.environ["CSGRAY_OUT"]
for index, path in enumerate(os.environ["CSGRAY_FCSTD"].split(os.pathsep)):
    entry = {"file": path, "stl": []}
    try:
        overrides = gui_visibility(path)
        doc = FreeCAD.openDocument(path)
        for name, v in overrides.items():
            o = doc.getObject(name)
            if o is not None:
                o.Visibility = v  # Part.getShape of containers reads the members' Visibility
        visible = lambda o: o.Visibility
        entry["types"] = sorted({o.TypeId for o in doc.Objects})
        solids, entry["shown"] = shown_solids(doc, visible)
        if solids:
            box = solids[0].BoundBox
            for s in solids[1:]:
                box.add(s.BoundBox)
            entry["tolerance"] = tolerance = max(box.DiagonalLength, 1e-9) * 1e-3
            for k, s in enumerate(solids):
                stl = os.path.join(out_dir, "%d_%d.stl" % (index, k))
                Mesh.Mesh(s.tessellate(tolerance)).write(stl)
                entry["stl"].append(stl)
        for d in list(FreeCAD.listDocuments().values()):  # linked documents were opened too
            FreeCAD.closeDocument(d.Name)
    except Exception as e:  # reported to the test, which fails with it
        entry["exception"] = repr(e)
    results.append(entry)

with open(os.path.join(out_dir, "index.json"), "w") as f:
    json.dump(results, f, indent=1)
