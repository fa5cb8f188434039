# Run by freecadcmd for bench/freecad_speed.py: opens $CSGRAY_BENCH_DOC and tessellates every
# shape FreeCAD would show with the parameters FreeCAD's view provider gives OCCT
# (ViewProviderPartExt: BRepMesh_IncrementalMesh, absolute deflection of Deviation 0.5 % of the
# mean bounding-box side, AngularDeflection 28.5 deg; freecadcmd has no view providers to read
# per-object values from). MeshPart.meshFromShape makes exactly that call; Part.Shape.tessellate
# would not do: it takes no angle and gives about 3 times the triangles. Prints the count of
# shapes and triangles, so the bench can check that FreeCAD did the work.
import os
import time

import FreeCAD
import MeshPart

CONTAINERS = ("App::Part", "App::DocumentObjectGroup", "PartDesign::Body")

start = time.time()
doc = FreeCAD.openDocument(os.environ["CSGRAY_BENCH_DOC"])


def shown(obj):
    if not getattr(obj, "Visibility", True) or not hasattr(obj, "Shape"):
        return False
    if obj.TypeId in ("App::Part", "App::DocumentObjectGroup", "App::Origin") or obj.TypeId.startswith("Sketcher::"):
        return False
    parent = obj.getParentGeoFeatureGroup()
    if parent is not None and parent.TypeId == "PartDesign::Body":
        return False  # the body shows its tip
    # Consumed by a visible feature (a boolean's inputs, a fillet's base): hidden, as the GUI does.
    return not any(getattr(user, "Visibility", False) and user.TypeId not in CONTAINERS for user in obj.InList)


shapes = triangles = 0
for obj in doc.Objects:
    if not shown(obj):
        continue
    shape = obj.Shape
    if shape.isNull() or not shape.Faces:
        continue
    box = shape.BoundBox
    deflection = max((box.XLength + box.YLength + box.ZLength) / 300.0 * 0.5, 1e-7)
    mesh = MeshPart.meshFromShape(Shape=shape, LinearDeflection=deflection, AngularDeflection=28.5 * 3.141592653589793 / 180,
                                  Relative=False)
    shapes += 1
    triangles += mesh.CountFacets
print("CSGRAY_BENCH shapes=%d triangles=%d seconds=%.3f" % (shapes, triangles, time.time() - start))
