# Run by freecadcmd from tests/importers/freecad/face_colors_test.cpp: a document FreeCAD
# itself builds and saves (a box, a cylinder, a sphere), then given the view-provider colours the
# GUI would save for it (freecadcmd has no GUI and writes no GuiDocument.xml): GuiDocument.xml
# and DiffuseColor data files exactly as FreeCAD 0.20/0.21 stores them (the shipped
# Mod/Fem/femtest/data/calculix/*.FCStd hold the same), written into the archive here.
#  - Box: one DiffuseColor entry per face, in FreeCAD's face order (Shape.Faces is
#    TopExp::MapShapes order, the order DiffuseColor counts faces in).
#  - Glass: ShapeColor with Transparency 40 (and DiffuseColor's single entry, as the GUI writes).
#  - Plain: a view provider without colours: FreeCAD's default grey.
# $CSGRAY_OUT gets face_colors.FCStd and face_colors.json (per box face: centre, outward
# normal, colour 0-255; the other objects' colours and transparency).
import json
import os
import struct
import zipfile

import FreeCAD
import Part

out = os.environ["CSGRAY_OUT"]
doc = FreeCAD.newDocument("FaceColors")
box = doc.addObject("Part::Box", "Box")
box.Length, box.Width, box.Height = 10, 20, 30
glass = doc.addObject("Part::Sphere", "Glass")
glass.Radius = 4
glass.Placement.Base = FreeCAD.Vector(-20, 0, 0)
plain = doc.addObject("Part::Cylinder", "Plain")
plain.Radius, plain.Height = 3, 5
plain.Placement.Base = FreeCAD.Vector(30, 0, 0)
doc.recompute()
path = os.path.join(out, "face_colors.FCStd")
doc.saveAs(path)

palette = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (0, 255, 255), (255, 0, 255)]
centre = box.Shape.BoundBox.Center
faces = []
for k, f in enumerate(box.Shape.Faces):
    c = f.CenterOfMass
    u0, u1, v0, v1 = f.ParameterRange
    n = f.normalAt(0.5 * (u0 + u1), 0.5 * (v0 + v1))
    if n.dot(c - centre) < 0:  # outward, whatever the face's orientation
        n = -n
    faces.append({"center": [c.x, c.y, c.z], "normal": [n.x, n.y, n.z], "color": list(palette[k])})


def packed(rgb, transparency=0):
    # App::Color::getPackedValue: r << 24 | g << 16 | b << 8 | a, a the transparency byte.
    return (rgb[0] << 24) | (rgb[1] << 16) | (rgb[2] << 8) | transparency


def color_list(colors):
    # PropertyColorList::SaveDocFile: a uint32 count, then the packed colours, little-endian.
    return struct.pack("<I", len(colors)) + b"".join(struct.pack("<I", c) for c in colors)


glass_rgb, glass_transparency = (51, 102, 204), 40


def provider(name, props):
    body = "".join(props)
    return ('        <ViewProvider name="%s" expanded="0">\n            <Properties Count="%d" TransientCount="0">\n%s'
            '            </Properties>\n        </ViewProvider>\n' % (name, len(props), body))


def prop(name, type_, inner):
    return ('                <Property name="%s" type="%s" status="1">\n                    %s\n'
            '                </Property>\n' % (name, type_, inner))


visible = prop("Visibility", "App::PropertyBool", '<Bool value="true"/>')
providers = [
    provider("Box", [prop("DiffuseColor", "App::PropertyColorList", '<ColorList file="DiffuseColor"/>'),
                     prop("ShapeColor", "App::PropertyColor", '<PropertyColor value="%d"/>' % packed((204, 204, 204))),
                     prop("Transparency", "App::PropertyPercent", '<Integer value="0"/>'), visible]),
    provider("Glass", [prop("DiffuseColor", "App::PropertyColorList", '<ColorList file="DiffuseColor1"/>'),
                       prop("ShapeColor", "App::PropertyColor", '<PropertyColor value="%d"/>' % packed(glass_rgb)),
                       prop("Transparency", "App::PropertyPercent", '<Integer value="%d"/>' % glass_transparency),
                       visible]),
    provider("Plain", [visible]),
]
gui = ('<?xml version=\'1.0\' encoding=\'utf-8\'?>\n<!--\n FreeCAD Document, see https://www.freecadweb.org for more information...\n-->\n'
       '<Document SchemaVersion="1" HasExpansion="1">\n    <ViewProviderData Count="3">\n%s    </ViewProviderData>\n'
       '    <Camera settings=""/>\n</Document>\n' % "".join(providers))
extra = {
    "GuiDocument.xml": gui.encode("utf-8"),
    "DiffuseColor": color_list([packed(f["color"]) for f in faces]),
    "DiffuseColor1": color_list([packed(glass_rgb, round(glass_transparency * 255 / 100))]),
}
with zipfile.ZipFile(path) as z:
    entries = [(i, z.read(i.filename)) for i in z.infolist() if i.filename not in extra]
with zipfile.ZipFile(path + ".tmp", "w", zipfile.ZIP_DEFLATED) as z:
    for info, data in entries:
        z.writestr(info, data)
    for name, data in extra.items():
        z.writestr(name, data)
os.replace(path + ".tmp", path)
with open(os.path.join(out, "face_colors.json"), "w") as f:
    json.dump({"faces": faces, "glass": {"color": list(glass_rgb), "transparency": glass_transparency},
               "plain_default": [204, 204, 204]}, f)
