// Objects OpenSCAD's preview draws that the model does not own: `#` (highlight: part of the model
// and drawn again, translucent red, whole, even where it was subtracted) and `%` (background: not
// part of the model at all, drawn translucent grey). An importer hands them over beside the tree;
// compare, convert and the exact mesh never see them (docs/translucency.md).
#pragma once
#include <vector>

#include "core/tree.h"

namespace csgray {

enum class OverlayKind { Highlight, Background };

struct OverlayTree {
    OverlayKind kind = OverlayKind::Highlight;
    Tree tree;  // its own primitives and nodes; colours already the ones to draw (overlay_colored)
};

// OpenSCAD 2021.01's Renderer colormap: HIGHLIGHT {255, 81, 81, 128}, BACKGROUND {180, 180, 180,
// 128}. Colour schemes do not change them.
inline Color overlay_color(OverlayKind kind) {
    return kind == OverlayKind::Highlight ? Color{255 / 255.f, 81 / 255.f, 81 / 255.f, 128 / 255.f}
                                          : Color{180 / 255.f, 180 / 255.f, 180 / 255.f, 128 / 255.f};
}

// Renderer::setColor in 2021.01: a highlight is always the highlight colour; a background object
// keeps its own color() (alpha included) and takes the background colour where it has none.
inline void overlay_colored(OverlayTree& o) {
    for (Primitive& p : o.tree.primitives) {
        if (o.kind == OverlayKind::Highlight || !p.has_color) p.color = overlay_color(o.kind);
        p.has_color = true;
    }
}

}  // namespace csgray
