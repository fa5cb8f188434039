# Builds the FreeCAD fixture documents the importer tests read, with the real FreeCAD:
#   HOME=$(mktemp -d) CSGRAY_FIXTURE_DIR=out/ freecadcmd tests/importers/freecad/make_fixtures.py
# Writes out/<name>.FCStd per fixture plus out/reference.json: per fixture FreeCAD's own volume
# of what it shows (the fused shapes of the objects listed as shown), its bounding box, and
# sample points with FreeCAD's isInside verdict, kept only where they lie clearly off the surface
# so that tessellation cannot flip them. The list of shown objects is written here by hand on
# purpose: the importer decides visibility on its own and the tests compare.
#
# freecadcmd has no GUI, so nothing hides a boolean's operands as FreeCAD's GUI does when it
# makes the boolean: consumed() does that here, and FreeCAD then shows exactly the objects whose
# stored Visibility is true. Besides the geometry fixtures, some hold what real documents hold:
# links and link arrays, documents linked from other files (written beside, under lib/ and
# sub/), objects without geometry, Draft/Part features kept only as stored shapes, and a
# document in the pre-0.19 form with Visibility only in GuiDocument.xml. FreeCAD's own
# tessellation of each, shown objects chosen by FreeCAD's rules, is the judge in
# tests/importers/freecad/corpus_test.cpp (freecad_shapes.py).
import json
import math
import os
import random

import FreeCAD as App
import Part
import Sketcher

V = App.Vector
OUT = os.environ.get("CSGRAY_FIXTURE_DIR", ".")


def place(x, y, z, axis=(0, 0, 1), angle=0.0):
    return App.Placement(V(x, y, z), App.Rotation(V(*axis), angle))


def prim(doc, kind, name, placement=None, **props):
    o = doc.addObject("Part::" + kind, name)
    for k, v in props.items():
        setattr(o, k, v)
    if placement is not None:
        o.Placement = placement
    return o


def consumed(*objects):
    # What FreeCAD's GUI does to a feature's inputs when it makes the feature.
    for o in objects:
        o.Visibility = False


def world_shape(o):
    # An object's shape (a link's too: Part.getShape follows it) is in its container's frame;
    # the containers' placements come on top.
    s = Part.getShape(o).copy()
    container = o.getParentGeoFeatureGroup()
    if container is not None:
        s.Placement = container.getGlobalPlacement().multiply(s.Placement)
    return s


def reference(doc, shown, seed):
    shapes = [world_shape(o) for o in shown]
    fused = shapes[0] if len(shapes) == 1 else shapes[0].fuse(shapes[1:])
    bb = fused.BoundBox
    shell = Part.Compound(fused.Faces)
    rng = random.Random(seed)
    # Half the samples inside, half outside, drawn from the shown shapes' own boxes so that
    # small parts get some; each clear of the surface by a few percent of its shape's size.
    want = {True: 30, False: 30}
    samples = []
    for _ in range(4000):
        if not any(want.values()):
            break
        sb = rng.choice(shapes).BoundBox
        margin = min(0.02 * bb.DiagonalLength, 0.05 * sb.DiagonalLength)
        p = V(rng.uniform(sb.XMin - margin, sb.XMax + margin),
              rng.uniform(sb.YMin - margin, sb.YMax + margin),
              rng.uniform(sb.ZMin - margin, sb.ZMax + margin))
        inside = bool(fused.isInside(p, 1e-7, True))
        if want[inside] == 0 or shell.distToShape(Part.Vertex(p))[0] < margin:
            continue
        want[inside] -= 1
        samples.append([p.x, p.y, p.z, inside])
    return {
        "volume": fused.Volume,
        "bounds": [bb.XMin, bb.YMin, bb.ZMin, bb.XMax, bb.YMax, bb.ZMax],
        "shown": sorted(o.Name for o in shown),
        "samples": samples,
    }


def primitives(doc):
    s = [
        prim(doc, "Box", "Box", place(0, 0, 0, (1, 1, 0), 30), Length=4, Width=3, Height=2),
        prim(doc, "Cylinder", "Cylinder", place(15, 0, 0, (1, 0, 0), 60), Radius=2, Height=5),
        prim(doc, "Sphere", "Sphere", place(30, 0, 0), Radius=3),
        prim(doc, "Cone", "Cone", place(0, 15, 0, (0, 1, 1), 45), Radius1=3, Radius2=1, Height=4),
        prim(doc, "Cone", "Apex", place(15, 15, 0, (1, 0, 0), 180), Radius1=0, Radius2=2, Height=3),
        prim(doc, "Torus", "Torus", place(30, 15, 0, (1, 0, 0), 70), Radius1=3, Radius2=1),
        prim(doc, "Ellipsoid", "Ellipsoid", place(0, 30, 0, (0, 1, 0), 20), Radius1=1.5, Radius2=3, Radius3=2),
        prim(doc, "Wedge", "Wedge", place(15, 30, 0, (1, 2, 3), 40)),
        prim(doc, "Prism", "Prism", place(30, 30, 0, (0, 0, 1), 10), Polygon=6, Circumradius=2, Height=5),
    ]
    s[0].Label = "Brick"  # Label differs from Name: provenance shows both
    return s


def sectors(doc):
    return [
        prim(doc, "Cylinder", "Quarter", place(0, 0, 0, (0, 0, 1), 15), Radius=3, Height=2, Angle=90),
        prim(doc, "Cylinder", "ThreeQuarter", place(10, 0, 0, (1, 0, 0), 30), Radius=3, Height=2, Angle=270),
        prim(doc, "Cone", "ConeSector", place(20, 0, 0), Radius1=3, Radius2=1, Height=3, Angle=200),
        prim(doc, "Sphere", "SphereBand", place(0, 10, 0, (0, 1, 0), 25), Radius=3, Angle1=-30, Angle2=60, Angle3=250),
        prim(doc, "Sphere", "SphereWedge", place(10, 10, 0), Radius=3, Angle3=120),
        prim(doc, "Ellipsoid", "EllipsoidSector", place(20, 10, 0), Radius1=2, Radius2=3, Radius3=1.5,
             Angle1=-45, Angle2=80, Angle3=300),
        prim(doc, "Torus", "TorusSector", place(0, 22, 0, (1, 0, 0), 20), Radius1=3, Radius2=1, Angle3=200),
        prim(doc, "Torus", "TorusProfile", place(12, 22, 0), Radius1=3, Radius2=1, Angle1=-90, Angle2=90),
        prim(doc, "Prism", "Triangle", place(22, 22, 0), Polygon=3, Circumradius=2, Height=3),
    ]


def booleans(doc):
    a = prim(doc, "Box", "CutBase", place(0, 0, 0, (0, 0, 1), 20), Length=4, Width=4, Height=4)
    b = prim(doc, "Cylinder", "CutTool", place(2, 2, -1, (1, 0, 0), 10), Radius=1, Height=6)
    cut = doc.addObject("Part::Cut", "Cut")
    cut.Base, cut.Tool = a, b
    c = prim(doc, "Sphere", "FuseA", place(12, 0, 0), Radius=2)
    d = prim(doc, "Box", "FuseB", place(12, 0, 0, (1, 1, 1), 30), Length=3, Width=3, Height=3)
    fuse = doc.addObject("Part::Fuse", "Fuse")
    fuse.Base, fuse.Tool = c, d
    e = prim(doc, "Box", "CommonA", place(-1.5, -1.5, -1.5), Length=3, Width=3, Height=3)
    f = prim(doc, "Sphere", "CommonB", Radius=1.9)
    common = doc.addObject("Part::Common", "Common")
    common.Base, common.Tool = e, f
    common.Placement = place(24, 0, 0, (0, 1, 0), 35)  # a boolean's own placement moves its result
    g = [prim(doc, "Cylinder", "MF%d" % i, place(0, 12, 0, (1, 0, 0), 90 * i), Radius=1, Height=3) for i in range(3)]
    mf = doc.addObject("Part::MultiFuse", "MultiFuse")
    mf.Shapes = g
    h = [prim(doc, "Cylinder", "MC%d" % i, place(12, 12, -3, (1, 0, 0) if i == 1 else (0, 1, 0) if i == 2 else (0, 0, 1),
                                               0 if i == 0 else 90), Radius=1.5, Height=6) for i in range(3)]
    h[1].Placement = App.Placement(V(12, 15, 0), App.Rotation(V(1, 0, 0), 90))
    h[2].Placement = App.Placement(V(9, 12, 0), App.Rotation(V(0, 1, 0), 90))
    mc = doc.addObject("Part::MultiCommon", "MultiCommon")
    mc.Shapes = h
    # Nested: (MultiFuse of two boxes) minus a Common.
    i1 = prim(doc, "Box", "NBox1", place(20, 10, 0), Length=6, Width=4, Height=3)
    i2 = prim(doc, "Box", "NBox2", place(22, 12, 0, (0, 0, 1), 30), Length=4, Width=4, Height=5)
    nf = doc.addObject("Part::MultiFuse", "NestedFuse")
    nf.Shapes = [i1, i2]
    j1 = prim(doc, "Sphere", "NSphere", place(23, 12, 3), Radius=2)
    j2 = prim(doc, "Cylinder", "NCyl", place(23, 12, 0), Radius=1.2, Height=8)
    nc = doc.addObject("Part::Common", "NestedCommon")
    nc.Base, nc.Tool = j1, j2
    ncut = doc.addObject("Part::Cut", "NestedCut")
    ncut.Base, ncut.Tool = nf, nc
    consumed(a, b, c, d, e, f, *g, *h, i1, i2, nf, j1, j2, nc)
    return [cut, fuse, common, mf, mc, ncut]


def sketch_rectangle(sk, x0, y0, x1, y1):
    pts = [V(x0, y0, 0), V(x1, y0, 0), V(x1, y1, 0), V(x0, y1, 0)]
    for i in range(4):
        sk.addGeometry(Part.LineSegment(pts[i], pts[(i + 1) % 4]), False)
    for i in range(4):
        sk.addConstraint(Sketcher.Constraint("Coincident", i, 2, (i + 1) % 4, 1))


def containers(doc):
    outer = doc.addObject("App::Part", "Outer")
    outer.Placement = place(5, 0, 0, (0, 0, 1), 30)
    inner = doc.addObject("App::Part", "Inner")
    inner.Placement = place(0, 6, 1, (1, 0, 0), 20)
    outer.addObject(inner)
    box = prim(doc, "Box", "InnerBox", place(1, 0, 0, (0, 1, 0), 10), Length=2, Width=3, Height=1)
    inner.addObject(box)
    cb = prim(doc, "Box", "InnerCutBase", place(-6, 0, 0), Length=3, Width=3, Height=3)
    ct = prim(doc, "Sphere", "InnerCutTool", place(-6, 0, 3), Radius=1.5)
    cut = doc.addObject("Part::Cut", "InnerCut")
    cut.Base, cut.Tool = cb, ct
    for o in (cb, ct, cut):
        inner.addObject(o)
    consumed(cb, ct)

    body = doc.addObject("PartDesign::Body", "Body")
    outer.addObject(body)
    body.Placement = place(0, -8, 0, (0, 1, 0), 15)
    sk = body.newObject("Sketcher::SketchObject", "PadSketch")
    sk.Support = (body.Origin.OriginFeatures[3], [""])  # XY_Plane
    sk.MapMode = "FlatFace"
    sketch_rectangle(sk, 0, 0, 6, 4)
    pad = body.newObject("PartDesign::Pad", "Pad")
    pad.Profile = sk
    pad.Length = 3
    doc.recompute()
    sk2 = body.newObject("Sketcher::SketchObject", "PocketSketch")
    sk2.Support = (pad, ["Face6"])
    sk2.MapMode = "FlatFace"
    doc.recompute()
    # A circle on the pad's top face, centred in the rectangle (sketch frame = face frame).
    top = pad.Shape.Faces[5]
    c = top.CenterOfMass
    local = sk2.Placement.inverse().multVec(c)
    sk2.addGeometry(Part.Circle(V(local.x, local.y, 0), V(0, 0, 1), 1.2), False)
    pocket = body.newObject("PartDesign::Pocket", "Pocket")
    pocket.Profile = sk2
    pocket.Length = 2
    doc.recompute()
    consumed(sk, pad, sk2)  # the body shows its Tip, as PartDesign leaves it

    top_body = doc.addObject("PartDesign::Body", "TopBody")
    top_body.Placement = place(-10, 10, 0, (1, 1, 0), 40)
    sk3 = top_body.newObject("Sketcher::SketchObject", "RevSketch")
    sk3.Support = (top_body.Origin.OriginFeatures[4], [""])  # XZ_Plane
    sk3.MapMode = "FlatFace"
    sketch_rectangle(sk3, 1, 0, 3, 2)
    rev = top_body.newObject("PartDesign::Revolution", "Revolution")
    rev.Profile = sk3
    rev.ReferenceAxis = (sk3, ["V_Axis"])
    rev.Angle = 360
    consumed(sk3)
    return [box, cut, body, top_body]


def breps(doc):
    f = doc.addObject("Part::Feature", "Rounded")
    cube = Part.makeBox(4, 3, 2)
    f.Shape = cube.makeFillet(0.5, cube.Edges)
    f.Placement = place(0, 0, 0, (1, 0, 1), 25)
    g = doc.addObject("Part::Feature", "Imported")
    circle = Part.Wire(Part.makeCircle(1.5))
    square = Part.makeRegularPolygon(2, 4) if hasattr(Part, "makeRegularPolygon") else Part.makePolygon(
        [V(2, 0, 4), V(0, 2, 4), V(-2, 0, 4), V(0, -2, 4), V(2, 0, 4)])
    g.Shape = Part.makeLoft([circle, square], True)
    g.Placement = place(10, 0, 0)
    base = prim(doc, "Box", "FilletBase", place(20, 0, 0), Length=3, Width=3, Height=3)
    fil = doc.addObject("Part::Fillet", "Fillet")
    fil.Base = base
    fil.Edges = [(i + 1, 0.6, 0.6) for i in range(12)]
    consumed(base)
    return [f, g, fil]


def visibility(doc):
    hidden = prim(doc, "Box", "Hidden", place(0, 10, 0), Length=2, Width=2, Height=2)
    hidden.Visibility = False
    shown = prim(doc, "Sphere", "Shown", place(0, 0, 0), Radius=2)
    a = prim(doc, "Box", "HiddenCutBase", place(8, 0, 0), Length=3, Width=3, Height=3)
    b = prim(doc, "Cylinder", "HiddenCutTool", place(9.5, 1.5, -1), Radius=1, Height=5)
    cut = doc.addObject("Part::Cut", "HiddenCut")
    cut.Base, cut.Tool = a, b
    cut.Visibility = False  # a hidden boolean consumes nothing: its visible inputs show
    c = prim(doc, "Box", "VisibleCutBase", place(16, 0, 0), Length=3, Width=3, Height=3)
    d = prim(doc, "Sphere", "VisibleCutTool", place(16, 0, 0), Radius=2)
    vcut = doc.addObject("Part::Cut", "VisibleCut")
    vcut.Base, vcut.Tool = c, d
    consumed(c, d)
    # A visible Cut whose base the user shows again: FreeCAD draws both.
    e = prim(doc, "Box", "ShownOperand", place(24, 0, 0), Length=3, Width=3, Height=3)
    f = prim(doc, "Sphere", "HiddenOperand", place(24, 0, 0), Radius=2)
    scut = doc.addObject("Part::Cut", "CutOfShown")
    scut.Base, scut.Tool = e, f
    scut.Placement = place(0, 0, 5)
    consumed(f)
    group = doc.addObject("App::Part", "HiddenPart")
    inside = prim(doc, "Box", "InHiddenPart", place(0, -10, 0), Length=1, Width=1, Height=1)
    group.addObject(inside)
    group.Visibility = False
    return [shown, a, b, vcut, e, scut]


def stale(doc):
    # Saved with Length 2; main() then edits Length to 5 in Document.xml, as a file whose
    # parameters changed after its last recompute (FreeCAD itself recomputes a primitive as soon
    # as a parameter is set, so only an edited file can hold a stale shape). A recompute
    # rebuilds from the parameters, so the importer trusts them (and warns).
    return [prim(doc, "Box", "StaleBox", Length=2, Width=2, Height=2)]


def link(doc, name, target, placement=None, **props):
    o = doc.addObject("App::Link", name)
    o.LinkedObject = target
    if placement is not None:
        o.Placement = placement
    for k, v in props.items():
        setattr(o, k, v)
    return o


def links(doc):
    # Links within one document: the target's own Placement is replaced by the link's unless
    # LinkTransform; ScaleVector scales; arrays place each element; a LinkGroup and an App::Part
    # (an assembly of links) move what they hold.
    box = prim(doc, "Box", "LinkedBox", place(10, 0, 0, (0, 0, 1), 20), Length=3, Width=2, Height=1)
    cyl = prim(doc, "Cylinder", "LinkedCylinder", place(0, 40, 0), Radius=1, Height=3)
    consumed(box, cyl)  # hidden originals: a link shows its target anyway
    plain = link(doc, "Plain", box, place(0, 0, 0, (1, 0, 0), 30))
    moved = link(doc, "Transformed", box, LinkTransform=True)
    moved.LinkPlacement = place(0, 6, 0)
    scaled = link(doc, "Scaled", cyl, place(0, 12, 0, (0, 1, 0), 45), ScaleVector=V(2, 1, 0.5))
    arr = link(doc, "Array", box, place(0, 20, 0))
    arr.ElementCount = 4
    doc.recompute()
    for i, e in enumerate(arr.ElementList):
        e.Placement = place(5 * i, 0, i, (0, 0, 1), 15 * i)
        e.ScaleVector = V(1, 1, 1 + 0.5 * i)
    arr.setElementVisible("2", False)
    flat = link(doc, "FlatArray", cyl, place(20, 30, 0))
    flat.ShowElement = False
    flat.ElementCount = 3
    # Uniform scales: Part.getShape (the judge) builds a non-uniformly scaled cylinder by
    # OCCT's GTransform into a shape whose box and tessellation miss the true one (a cylinder
    # of height 3 scaled 3 along its axis comes out 4.3 high, though its volume is right);
    # FreeCAD's GUI draws the exact scaled tessellation, as csgray does.
    flat.PlacementList = [place(4 * i, 0, 0, (1, 0, 0), 30 * i) for i in range(3)]
    flat.ScaleList = [V(1, 1, 1) * (1 + 0.5 * i) for i in range(3)]
    sphere = prim(doc, "Sphere", "GroupSphere", place(0, 0, 2), Radius=1.5)
    lg = doc.addObject("App::LinkGroup", "LinkGroup")
    lg.ElementList = [sphere, link(doc, "GroupLink", cyl, place(4, 0, 0))]
    lg.Placement = place(-15, 0, 0, (0, 0, 1), 30)
    # Assembly: an App::Part of links to another App::Part (a sub-assembly), itself placed.
    sub = doc.addObject("App::Part", "SubAssembly")
    sub.Placement = place(0, -20, 0)
    sub.addObject(prim(doc, "Box", "SubBox", place(0, 0, 0), Length=2, Width=2, Height=2))
    sub.addObject(prim(doc, "Sphere", "SubSphere", place(1, 1, 3), Radius=1))
    sub.Visibility = False
    asm = doc.addObject("App::Part", "Assembly")
    asm.Placement = place(-20, -30, 0, (0, 0, 1), 10)
    asm.addObject(link(doc, "Instance1", sub, place(0, 0, 0)))
    asm.addObject(link(doc, "Instance2", sub, place(6, 0, 0, (0, 1, 0), 90), LinkTransform=True))
    # A link to an object inside another (a sub-name, as the GUI makes from a selection).
    inner = link(doc, "SubLink", None, place(10, -20, 0))
    inner.LinkedObject = (sub, "SubSphere.")
    return [plain, moved, scaled, arr, flat, lg, asm, inner]


def xlinks(doc):
    # Links to objects of other files, by relative paths as FreeCAD stores them: lib/parts.FCStd
    # (a part and a body) and sub/sub.FCStd, itself an assembly linking ../lib/parts.FCStd.
    os.makedirs(os.path.join(OUT, "lib"), exist_ok=True)
    os.makedirs(os.path.join(OUT, "sub"), exist_ok=True)
    lib = App.newDocument("parts")
    part = lib.addObject("App::Part", "Bracket")
    part.Placement = place(1, 0, 0)
    base = prim(lib, "Box", "Plate", Length=6, Width=4, Height=1)
    hole = prim(lib, "Cylinder", "Hole", place(3, 2, -1), Radius=1, Height=3)
    cut = lib.addObject("Part::Cut", "Drilled")
    cut.Base, cut.Tool = base, hole
    consumed(base, hole)
    for o in (base, hole, cut):
        part.addObject(o)
    peg = prim(lib, "Cylinder", "Peg", place(0, 0, 0, (1, 0, 0), 90), Radius=0.8, Height=4)
    lib.recompute()
    lib.saveAs(os.path.join(OUT, "lib", "parts.FCStd"))
    sub = App.newDocument("sub")
    sub.saveAs(os.path.join(OUT, "sub", "sub.FCStd"))
    sasm = sub.addObject("App::Part", "SubAssembly")
    sasm.addObject(link(sub, "SubBracket", part, place(0, 0, 2, (0, 0, 1), 90)))
    sasm.addObject(link(sub, "SubPeg", peg, place(0, 0, 0), LinkTransform=True))
    sub.recompute()
    sub.save()
    doc.saveAs(os.path.join(OUT, "xlinks.FCStd"))
    asm = doc.addObject("App::Part", "Assembly")
    asm.Placement = place(0, 0, 0, (0, 0, 1), 15)
    asm.addObject(link(doc, "Bracket1", part, place(0, 0, 0)))
    asm.addObject(link(doc, "Bracket2", part, place(10, 0, 0, (1, 0, 0), 180)))
    asm.addObject(link(doc, "Nested", sasm, place(0, 12, 0)))
    local = prim(doc, "Sphere", "Local", place(-5, 0, 0), Radius=1.5)
    doc.recompute()
    return [asm, local]


def nongeometric(doc):
    # What real documents hold beside solids: a drawing page, a FEM analysis with its material,
    # mesh and result, a CAM job (with its stock and tool controller), a spreadsheet, a
    # property bag, an unshown sketch. Only the box and the CAM stock... the stock is hidden.
    import ObjectsFem
    from PathScripts import PathJob
    box = prim(doc, "Box", "Solid", Length=4, Width=3, Height=2)
    doc.addObject("TechDraw::DrawPage", "Page")
    sheet = doc.addObject("Spreadsheet::Sheet", "Sheet")
    sheet.set("A1", "42")
    analysis = ObjectsFem.makeAnalysis(doc, "Analysis")
    analysis.addObject(ObjectsFem.makeMaterialSolid(doc, "Material"))
    analysis.addObject(ObjectsFem.makeMeshGmsh(doc, "FEMMesh"))
    analysis.addObject(ObjectsFem.makeResultMechanical(doc, "Result"))
    bag = doc.addObject("App::FeaturePython", "Bag")
    bag.addProperty("App::PropertyString", "Note").Note = "no geometry"
    sk = doc.addObject("Sketcher::SketchObject", "Sketch")
    sketch_rectangle(sk, 0, 0, 2, 2)
    sk.Visibility = False
    doc.recompute()
    job = PathJob.Create("Job", [box])
    doc.recompute()
    for o in doc.Objects:  # the job's stock and model clone are hidden as the CAM GUI leaves them
        if o not in (box,) and o.TypeId.startswith("Part::") and o.Visibility:
            o.Visibility = False
    return [box]


def features(doc):
    # Features read from their stored shapes: Part::Mirroring whose source stays shown (FreeCAD
    # draws both), Part::Compound, Part::Refine, a Draft clone and a Draft array.
    import Draft
    src = prim(doc, "Box", "MirrorSource", place(1, 0, 0), Length=3, Width=2, Height=2)
    mirror = doc.addObject("Part::Mirroring", "Mirror")
    mirror.Source = src
    mirror.Normal = V(1, 0, 0)
    a = prim(doc, "Sphere", "CompoundA", place(0, 10, 0), Radius=1.5)
    b = prim(doc, "Cylinder", "CompoundB", place(3, 10, 0), Radius=1, Height=3)
    compound = doc.addObject("Part::Compound", "Compound")
    compound.Links = [a, b]
    consumed(a, b)
    c = prim(doc, "Box", "FuseLeft", place(10, 0, 0), Length=2, Width=2, Height=2)
    d = prim(doc, "Box", "FuseRight", place(12, 0, 0), Length=2, Width=2, Height=2)
    fuse = doc.addObject("Part::MultiFuse", "Fused")
    fuse.Shapes = [c, d]
    consumed(c, d)
    doc.recompute()
    refine = doc.addObject("Part::Refine", "Refined")
    refine.Source = fuse
    consumed(fuse)
    e = prim(doc, "Cone", "CloneSource", place(0, 20, 0), Radius1=2, Radius2=0.5, Height=3)
    doc.recompute()
    clone = Draft.make_clone(e)
    clone.Placement = place(6, 20, 0, (1, 0, 0), 40)
    f = prim(doc, "Box", "ArrayCell", place(10, 10, 0), Length=1, Width=1, Height=1)
    doc.recompute()
    array = Draft.make_ortho_array(f, V(3, 0, 0), V(0, 3, 0), V(0, 0, 3), 3, 2, 1)
    consumed(e, f)
    return [src, mirror, compound, refine, clone, array]


def oldstyle(doc):
    # Saved as FreeCAD 0.18 and older did: main() moves every Visibility into GuiDocument.xml.
    shown = prim(doc, "Box", "OldShown", Length=2, Width=2, Height=2)
    hidden = prim(doc, "Sphere", "OldHidden", place(5, 0, 0), Radius=1)
    hidden.Visibility = False
    cut_base = prim(doc, "Box", "OldBase", place(10, 0, 0), Length=3, Width=3, Height=3)
    cut_tool = prim(doc, "Cylinder", "OldTool", place(11.5, 1.5, -1), Radius=1, Height=5)
    cut = doc.addObject("Part::Cut", "OldCut")
    cut.Base, cut.Tool = cut_base, cut_tool
    consumed(cut_base, cut_tool)
    return [shown, cut]


def make_oldstyle(path):
    # Document.xml without Visibility (its Properties counts kept right, FreeCAD reads by count)
    # and a GuiDocument.xml with each view provider's Visibility, as FreeCAD 0.18 wrote them.
    import re
    import zipfile
    with zipfile.ZipFile(path) as z:
        entries = [(i, z.read(i.filename)) for i in z.infolist()]
    visibility = {}
    out = []
    for info, data in entries:
        if info.filename == "Document.xml":
            text = data.decode("utf-8")
            def strip(m):
                body = m.group(2)
                vis = re.search(r'<Property name="Visibility" type="App::PropertyBool"[^>]*>\s*<Bool value="(\w+)"/>\s*</Property>\s*', body)
                if vis:
                    visibility[m.group(1)] = vis.group(1)
                    body = body.replace(vis.group(0), "")
                    count = len(re.findall(r'<Property name=', body))
                    body = re.sub(r'<Properties Count="\d+"', '<Properties Count="%d"' % count, body, count=1)
                return '<Object name="%s"%s</Object>' % (m.group(1), body)
            data_at = text.index("<ObjectData")
            text = text[:data_at] + re.sub(r'<Object name="([^"]+)"(.*?)</Object>', strip, text[data_at:], flags=re.S)
            data = text.encode("utf-8")
        out.append((info, data))
    gui = ['<?xml version=\'1.0\' encoding=\'utf-8\'?>', '<Document SchemaVersion="1">',
           '    <ViewProviderData Count="%d">' % len(visibility)]
    for name, v in visibility.items():
        gui += ['        <ViewProvider name="%s" expanded="0">' % name, '            <Properties Count="1">',
                '                <Property name="Visibility" type="App::PropertyBool" status="1">',
                '                    <Bool value="%s"/>' % v, '                </Property>', '            </Properties>',
                '        </ViewProvider>']
    gui += ['    </ViewProviderData>', '</Document>', '']
    with zipfile.ZipFile(path + ".tmp", "w", zipfile.ZIP_DEFLATED) as z:
        for info, data in out:
            z.writestr(info, data)
        z.writestr("GuiDocument.xml", "\n".join(gui))
    os.replace(path + ".tmp", path)


def make_stale(path):
    import zipfile
    with zipfile.ZipFile(path) as z:
        entries = [(i, z.read(i.filename)) for i in z.infolist()]
    with zipfile.ZipFile(path + ".tmp", "w", zipfile.ZIP_DEFLATED) as z:
        for info, data in entries:
            if info.filename == "Document.xml":
                text = data.decode("utf-8")
                at = text.index('<Property name="Length"')
                old = '<Float value="2.0000000000000000"/>'
                end = text.index(old, at)
                data = (text[:end] + '<Float value="5.0000000000000000"/>' + text[end + len(old):]).encode("utf-8")
            z.writestr(info, data)
    os.replace(path + ".tmp", path)


FIXTURES = [
    ("primitives", primitives),
    ("sectors", sectors),
    ("booleans", booleans),
    ("containers", containers),
    ("breps", breps),
    ("breps_binary", breps),  # the same, saved with FreeCAD's SaveBinaryBrep option (.bin shapes)
    ("visibility", visibility),
    ("stale", stale),
    ("links", links),
    ("xlinks", xlinks),
    ("nongeometric", nongeometric),
    ("features", features),
    ("oldstyle", oldstyle),
]


def main():
    # Saving over an existing file would leave FCStd1 backups beside the fixtures.
    App.ParamGet("User parameter:BaseApp/Preferences/Document").SetBool("CreateBackupFiles", False)
    refs = {}
    for seed, (name, build) in enumerate(FIXTURES):
        doc = App.newDocument(name)
        shown = build(doc)
        doc.recompute()
        path = os.path.join(OUT, name + ".FCStd")
        prefs = App.ParamGet("User parameter:BaseApp/Preferences/Document")
        prefs.SetBool("SaveBinaryBrep", name.endswith("_binary"))
        doc.saveAs(path)
        prefs.SetBool("SaveBinaryBrep", False)
        if name == "oldstyle":
            App.closeDocument(doc.Name)
            make_oldstyle(path)
            doc = App.openDocument(path)
            shown = [doc.getObject(n) for n in ("OldShown", "OldCut")]
        if name == "stale":
            App.closeDocument(doc.Name)
            make_stale(path)
            doc = App.openDocument(path)
            shown = [doc.getObject(o.Name) for o in [doc.StaleBox]]
            for o in shown:
                o.touch()  # an opened document is not recomputed until something is touched
            doc.recompute()
        refs[name] = reference(doc, shown, 1000 + seed)
        for d in list(App.listDocuments().values()):  # xlinks opened its linked documents
            App.closeDocument(d.Name)
    with open(os.path.join(OUT, "reference.json"), "w") as fh:
        json.dump(refs, fh, indent=1, sort_keys=True)
        fh.write("\n")


print("make_fixtures as", __name__)
main()
