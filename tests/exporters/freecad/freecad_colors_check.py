# Run by freecadcmd from tests/exporters/freecad/face_colors_export_test.cpp: opens each .FCStd in
# $CSGRAY_FCSTD (os.pathsep-separated) with FreeCAD, recomputes it, and reports, as JSON in
# $CSGRAY_RESULT (an object keyed by path), the objects
# FreeCAD shows (top-level objects, Visibility true) and the view-provider colours their
# GuiDocument.xml entries hold, parsed the way FreeCAD stores them (freecadcmd has no GUI to
# restore them into): ShapeColor (packed 0xRRGGBBTT), Transparency, DiffuseColor's data file.
import json
import os
import struct
import xml.etree.ElementTree as ET
import zipfile

import FreeCAD


def check(path):
    result = {}
    try:
        doc = FreeCAD.openDocument(path)
        doc.recompute()
        result["errors"] = [o.Name for o in doc.Objects if "Invalid" in o.State or "Error" in o.State]
        result["shown"] = [o.Name for o in doc.Objects if not o.InList and o.Visibility]
        FreeCAD.closeDocument(doc.Name)
        with zipfile.ZipFile(path) as z:
            gui = ET.fromstring(z.read("GuiDocument.xml"))
            looks = {}
            for vp in gui.find("ViewProviderData").findall("ViewProvider"):
                look = {}
                for p in vp.find("Properties").findall("Property"):
                    name = p.get("name")
                    if name == "ShapeColor":
                        v = int(p.find("PropertyColor").get("value"))
                        look["shape_color"] = [(v >> 24) & 255, (v >> 16) & 255, (v >> 8) & 255]
                    elif name == "Transparency":
                        look["transparency"] = int(p.find("Integer").get("value"))
                    elif name == "DiffuseColor":
                        data = z.read(p.find("ColorList").get("file"))
                        (count,) = struct.unpack_from("<I", data)
                        if len(data) != 4 + 4 * count:
                            raise ValueError("DiffuseColor data of %s has %d bytes for %d colours" % (vp.get("name"), len(data), count))
                        colors = struct.unpack_from("<%dI" % count, data, 4)
                        look["diffuse"] = [[(c >> 24) & 255, (c >> 16) & 255, (c >> 8) & 255, c & 255] for c in colors]
                    elif name == "Visibility":
                        look["visible"] = p.find("Bool").get("value") == "true"
                looks[vp.get("name")] = look
            result["looks"] = looks
    except Exception as e:  # reported to the test, which fails with it
        result["exception"] = repr(e)
    return result


results = {p: check(p) for p in os.environ["CSGRAY_FCSTD"].split(os.pathsep)}
with open(os.environ["CSGRAY_RESULT"], "w") as f:
    json.dump(results, f, indent=1)
