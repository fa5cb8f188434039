# Run by freecadcmd (bench/freecad_speed.py does, with HOME in a temporary folder and
# CSGRAY_BENCH_DIR naming the output folder): BRep-heavy documents for the FreeCAD speed bench,
# made the way a user's would be, saved by FreeCAD itself.
#  - gears.FCStd: four helical involute gears (PartDesign's fcgear profile, B-spline flanks,
#    lofted through a twisted copy of the profile);
#  - fillets.FCStd: six filleted blocks, drilled (the holes' rims filleted where OCCT can);
#  - lofts.FCStd: four smooth lofts through circles, ellipses and B-spline sections.
import math
import os

import FreeCAD
import Part
from FreeCAD import Base
from fcgear import fcgear, involute

out = os.environ["CSGRAY_BENCH_DIR"]


def save(doc, name):
    doc.recompute()
    doc.saveAs(os.path.join(out, name))
    backup = os.path.join(out, name + "1")  # FreeCAD's backup of an earlier file of that name
    if os.path.exists(backup):
        os.remove(backup)
    FreeCAD.closeDocument(doc.Name)


def helical_gear(module, teeth, height, twist_degrees):
    # fcgear's own builder, without the document object makeGear() would add.
    w = fcgear.FCWireBuilder()
    involute.CreateExternalGear(w, module, teeth, 20, True)
    profile = Part.Wire([o.toShape() for o in w.wire])
    top = profile.copy()
    top.rotate(Base.Vector(0, 0, 0), Base.Vector(0, 0, 1), twist_degrees)
    top.translate(Base.Vector(0, 0, height))
    return Part.makeLoft([profile, top], True, False)


doc = FreeCAD.newDocument("gears")
x = 0.0
for i, (teeth, module) in enumerate([(17, 2.0), (23, 2.0), (31, 1.5), (41, 1.5)]):
    gear = helical_gear(module, teeth, 12.0, 360.0 / teeth)
    radius = module * teeth / 2 + module
    gear.translate(Base.Vector(x + radius, 0, 0))
    x += 2 * radius + 2
    doc.addObject("Part::Feature", "Gear%d" % i).Shape = gear
save(doc, "gears.FCStd")

def is_circle(edge, radius):
    try:  # Edge.Curve raises for the curve types it cannot wrap (fillets' offset curves)
        return isinstance(edge.Curve, Part.Circle) and abs(edge.Curve.Radius - radius) < 1e-6
    except Exception:
        return False


doc = FreeCAD.newDocument("fillets")
for i in range(6):
    block = Part.makeBox(30, 20, 10, Base.Vector((i % 3) * 40, (i // 3) * 30, 0))
    block = block.makeFillet(1.0 + 0.1 * i, block.Edges)
    for k in range(3):
        hole = Part.makeCylinder(2.5 + i * 0.2, 10, Base.Vector((i % 3) * 40 + 7 + 8 * k, (i // 3) * 30 + 10, 0))
        block = block.cut(hole)
    # The holes' rims too, where OCCT manages (its fillets fail on some rims that meet others).
    rims = [e for e in block.Edges if is_circle(e, 2.5 + i * 0.2)]
    try:
        block = block.makeFillet(0.5, rims)
    except Part.OCCError:
        pass
    doc.addObject("Part::Feature", "Block%d" % i).Shape = block
save(doc, "fillets.FCStd")

doc = FreeCAD.newDocument("lofts")
for i in range(4):
    sections = []
    for k in range(5):
        z = 8.0 * k
        if k % 2 == 0:
            c = Part.Circle(Base.Vector(i * 40, 0, z), Base.Vector(0, 0, 1), 8 + 3 * math.sin(k + i))
            sections.append(Part.Wire(c.toShape()))
        else:
            pts = [Base.Vector(i * 40 + (9 + 2 * math.cos(5 * a + i)) * math.cos(a), (9 + 2 * math.cos(5 * a + i)) * math.sin(a), z)
                   for a in [j * 2 * math.pi / 16 for j in range(16)]]
            b = Part.BSplineCurve()
            b.interpolate(pts, PeriodicFlag=True)
            sections.append(Part.Wire(b.toShape()))
    doc.addObject("Part::Feature", "Loft%d" % i).Shape = Part.makeLoft(sections, True, False)
save(doc, "lofts.FCStd")
