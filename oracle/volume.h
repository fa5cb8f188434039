// The volume of a flat scene by the oracle: parallel rays on a dense square grid, each ray's
// inside length summed from the oracle's own per-primitive line crossings and the tree's
// membership between them. A judge for importers (a FreeCAD document's Shape.Volume) that
// shares nothing with the tracers.
#pragma once
#include "core/flat_scene.h"

namespace csgray {

struct VolumeOptions {
    int resolution = 200;  // rays across the larger side of the scene's box (square cells)
};

// Volume of the solid; 0 for an empty scene. The error shrinks with the cell size: about the
// surface area times cell size squared over the feature size, well under 1% at 200 for
// smooth solids a few cells across.
double oracle_volume(const FlatScene& scene, const VolumeOptions& options = {});

}  // namespace csgray
