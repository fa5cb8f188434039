// OpenSCAD 2021.01's font lookup (its FontCache) for text(): the font string goes through the same
// fontconfig configuration and pattern to a font file, which opens as a FreeType face sized as
// FreetypeRenderer sizes it. Lookups are cached process-wide (text() runs thousands of times in
// label-heavy models); faces are cached per thread, since an FT_Face may only be used by one
// thread at a time while subtrees are evaluated in parallel.
#pragma once
#include <string>
#include <vector>

// The FreeType and HarfBuzz types, without their headers in every includer.
typedef struct FT_FaceRec_* FT_Face;
typedef struct hb_font_t hb_font_t;

namespace csgray::geometry {

// A face opened from a font file, char size 1e5 (26.6) at 100 dpi as FreetypeRenderer sets it,
// with the charmap FontCache selects and its HarfBuzz font. Owned by the calling thread's cache:
// valid until that thread looks up more fonts than the cache keeps (kThreadFaces), so use it
// before the next font_face call on the same thread.
struct FontFace {
    FT_Face face = nullptr;
    hb_font_t* hb_font = nullptr;
    bool windows_symbol = false;  // FontCache::is_windows_symbol_font: codes in U+F000..U+F0FF
    std::string file;             // for messages
};

constexpr int kThreadFaces = 8;

// The face OpenSCAD renders `font` ("Family:style=Style", fontconfig's name syntax) with.
// Whitespace is trimmed; an empty string means FontCache::DEFAULT_FONT, "Liberation Sans:
// style=Regular". A family that is not installed gets fontconfig's best match, silently, as in
// openscad 2021.01. Returns false (face null) where OpenSCAD renders nothing: fontconfig or
// FreeType fails to start, no font matches, the file does not open or cannot be sized. Messages go
// to `messages` when given, in openscad's words where it prints one (it prints none when nothing
// matches, which fontconfig only does with no fonts at all, and none for a file that fails to
// open, where we say so); a face without a usable charmap is returned with openscad's warning.
bool font_face(const std::string& font, FontFace& out, std::vector<std::string>* messages = nullptr);

// The folders FontCache adds to fontconfig's own configuration, as found on this machine: the
// "fonts" folder of openscad's resource folder (found from the openscad on PATH as openscad finds
// it from its binary), $HOME/.fonts and each folder of $OPENSCAD_FONT_PATH (':'-separated), those
// that exist. For tests and diagnostics.
std::vector<std::string> openscad_font_folders();

}  // namespace csgray::geometry
