#include "geometry/font_lookup.h"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_IDS_H
#include <hb-ft.h>
#include <hb.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

namespace csgray::geometry {
namespace {

namespace fs = std::filesystem;

bool is_dir(const fs::path& p) {
    std::error_code ec;
    return !p.empty() && fs::is_directory(p, ec);
}

// openscad's resource folder: PlatformUtils::resourceBasePath from the folder of its binary (the
// Debian build is the Qt one, whose application folder is that of the resolved executable).
fs::path openscad_resource_folder() {
    const char* path_env = std::getenv("PATH");
    if (!path_env) return {};
    std::string paths = path_env;
    size_t start = 0;
    while (start <= paths.size()) {
        size_t end = paths.find(':', start);
        if (end == std::string::npos) end = paths.size();
        fs::path dir = paths.substr(start, end - start);
        start = end + 1;
        if (dir.empty()) dir = ".";
        std::error_code ec;
        fs::path exe = dir / "openscad";
        if (!fs::is_regular_file(exe, ec)) continue;
        fs::path app = fs::canonical(exe, ec).parent_path();
        if (ec) continue;
        for (const char* relative : {"../share/openscad", "../../share/openscad", ".", "..", "../.."}) {
            if (is_dir(app / relative / "color-schemes")) return fs::canonical(app / relative, ec);
        }
        return app;  // resourcedir defaults to the application folder
    }
    return {};
}

fs::path openscad_fonts_folder() {
    fs::path resources = openscad_resource_folder();
    return is_dir(resources / "fonts") ? resources / "fonts" : fs::path{};
}

std::vector<std::string> extra_font_folders() {
    std::vector<std::string> out;
    if (fs::path fonts = openscad_fonts_folder(); !fonts.empty()) {
        std::error_code ec;
        out.push_back(fs::canonical(fonts, ec).generic_string());
    }
    if (const char* home = std::getenv("HOME")) {
        if (is_dir(fs::path(home) / ".fonts")) out.push_back(std::string(home) + "/.fonts");
    }
    if (const char* env = std::getenv("OPENSCAD_FONT_PATH")) {
        std::string paths = env;
        size_t start = 0;
        while (start <= paths.size()) {
            size_t end = paths.find(':', start);
            if (end == std::string::npos) end = paths.size();
            fs::path p = paths.substr(start, end - start);
            start = end + 1;
            if (is_dir(p)) out.push_back(fs::absolute(p).string());
        }
    }
    return out;
}

// The process-wide fontconfig side of FontCache: its configuration, built once, and the font
// string -> (file, index) answers. fontconfig's matching is not documented as thread-safe on one
// configuration, so every call into it holds `mutex`.
struct FontconfigState {
    std::mutex mutex;
    FcConfig* config = nullptr;
    std::string init_error;
    std::map<std::string, std::pair<std::string, int>> matches;  // "" file: no match
};

FontconfigState& fontconfig_state() {
    static FontconfigState* state = [] {
        auto* s = new FontconfigState;  // never freed: faces opened from its answers outlive statics
        fs::path fonts = openscad_fonts_folder();
        std::error_code ec;
        // A bundled fonts.conf replaces the system configuration, as FontCache's constructor does.
        if (!fonts.empty() && fs::is_regular_file(fonts / "fonts.conf", ec))
            setenv("FONTCONFIG_PATH", fs::absolute(fonts).generic_string().c_str(), 0);
        s->config = FcInitLoadConfig();
        if (!s->config) {
            s->init_error = "Can't initialize fontconfig library, text() objects will not be rendered";
            return s;
        }
        if (!fonts.empty()) {
            FcConfigParseAndLoad(s->config, reinterpret_cast<const FcChar8*>(fonts.generic_string().c_str()), false);
        }
        for (const std::string& dir : extra_font_folders())
            FcConfigAppFontAddDir(s->config, reinterpret_cast<const FcChar8*>(dir.c_str()));
        FcConfigBuildFonts(s->config);
        return s;
    }();
    return *state;
}

// FontCache::find_face's trim (boost::algorithm::trim: isspace in the C locale) and default.
std::string lookup_name(const std::string& font) {
    size_t b = 0, e = font.size();
    while (b < e && std::isspace(static_cast<unsigned char>(font[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(font[e - 1]))) --e;
    std::string trimmed = font.substr(b, e - b);
    return trimmed.empty() ? "Liberation Sans:style=Regular" : trimmed;
}

// FontCache::find_face_fontconfig up to the file: the name parsed as a fontconfig pattern that
// must be an outline, scalable font, substituted by the configuration, then the best match.
bool match_font_file(const std::string& font, std::string& file, int& index, std::vector<std::string>* messages) {
    FontconfigState& s = fontconfig_state();
    std::lock_guard<std::mutex> lock(s.mutex);
    if (!s.config) {
        if (messages) messages->push_back(s.init_error);
        return false;
    }
    const std::string name = lookup_name(font);
    auto cached = s.matches.find(name);
    if (cached == s.matches.end()) {
        std::pair<std::string, int> answer{"", 0};
        if (FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(name.c_str()))) {
            FcValue yes;
            yes.type = FcTypeBool;
            yes.u.b = FcTrue;
            FcPatternAdd(pattern, FC_OUTLINE, yes, FcTrue);
            FcPatternAdd(pattern, FC_SCALABLE, yes, FcTrue);
            FcConfigSubstitute(s.config, pattern, FcMatchPattern);
            FcDefaultSubstitute(pattern);
            FcResult result;
            if (FcPattern* match = FcFontMatch(s.config, pattern, &result)) {
                FcValue file_value, index_value;
                if (FcPatternGet(match, FC_FILE, 0, &file_value) == FcResultMatch && file_value.type == FcTypeString &&
                    FcPatternGet(match, FC_INDEX, 0, &index_value) == FcResultMatch && index_value.type == FcTypeInteger)
                    answer = {reinterpret_cast<const char*>(file_value.u.s), index_value.u.i};
                FcPatternDestroy(match);
            }
            FcPatternDestroy(pattern);
        }
        cached = s.matches.emplace(name, std::move(answer)).first;
    }
    file = cached->second.first;
    index = cached->second.second;
    return !file.empty();
}

bool try_charmap(FT_Face face, int platform_id, int encoding_id) {
    for (int i = 0; i < face->num_charmaps; ++i) {
        FT_CharMap cm = face->charmaps[i];
        if (cm->platform_id == platform_id && (encoding_id < 0 || cm->encoding_id == encoding_id) &&
            FT_Set_Charmap(face, cm) == 0)
            return true;
    }
    return false;
}

bool is_windows_symbol_font(FT_Face face) {
    if (!face->charmap || face->charmap->platform_id != TT_PLATFORM_MICROSOFT ||
        face->charmap->encoding_id != TT_MS_ID_SYMBOL_CS)
        return false;
    FT_UInt gindex = 0;
    FT_ULong charcode = FT_Get_First_Char(face, &gindex);
    return gindex != 0 && charcode >= 0xf000;
}

// One thread's FreeType library and the faces it opened, most recently used last. Faces are
// opened once and sized once: FreetypeRenderer sets the same char size on every render, so a
// reused face and its HarfBuzz font give the same glyphs.
struct ThreadFaces {
    FT_Library library = nullptr;
    bool library_failed = false;
    struct Entry {
        std::string file;
        int index = 0;
        FontFace face;
    };
    std::vector<Entry> entries;

    static void close(FontFace& f) {
        if (f.hb_font) hb_font_destroy(f.hb_font);
        if (f.face) FT_Done_Face(f.face);
        f = {};
    }
    ~ThreadFaces() {
        for (Entry& e : entries) close(e.face);
        if (library) FT_Done_FreeType(library);
    }
};

thread_local ThreadFaces thread_faces;

// FT_New_Face, then FontCache's charmap choice: Unicode, else the first of its list that sets.
bool open_face(ThreadFaces& t, const std::string& font, const std::string& file, int index, FontFace& out,
               std::vector<std::string>* messages) {
    FT_Face face = nullptr;
    if (FT_New_Face(t.library, file.c_str(), index, &face) != 0) {
        if (messages) messages->push_back("Can't open font file '" + file + "'");
        return false;
    }
    if (FT_Select_Charmap(face, FT_ENCODING_UNICODE) != 0) {
        const bool set = try_charmap(face, TT_PLATFORM_MICROSOFT, TT_MS_ID_UNICODE_CS) ||
                         try_charmap(face, TT_PLATFORM_ISO, TT_ISO_ID_10646) ||
                         try_charmap(face, TT_PLATFORM_APPLE_UNICODE, -1) ||
                         try_charmap(face, TT_PLATFORM_MICROSOFT, TT_MS_ID_SYMBOL_CS) ||
                         try_charmap(face, TT_PLATFORM_MACINTOSH, TT_MAC_ID_ROMAN) ||
                         try_charmap(face, TT_PLATFORM_ISO, TT_ISO_ID_8859_1) ||
                         try_charmap(face, TT_PLATFORM_ISO, TT_ISO_ID_7BIT_ASCII);
        if (!set && messages)
            messages->push_back(std::string("Could not select a char map for font ") +
                                (face->family_name ? face->family_name : "") + "/" +
                                (face->style_name ? face->style_name : "") + "'");
    }
    // FreetypeRenderer::render: FT_Set_Char_Size(face, 0, scale = 1e5, 100, 100).
    if (FT_Set_Char_Size(face, 0, 100000, 100, 100) != 0) {
        if (messages) messages->push_back("Can't set font size for font " + font);
        FT_Done_Face(face);
        return false;
    }
    out.face = face;
    out.windows_symbol = is_windows_symbol_font(face);
    out.hb_font = hb_ft_font_create(face, nullptr);  // after sizing: hb_ft reads the size now
    out.file = file;
    return true;
}

}  // namespace

bool font_face(const std::string& font, FontFace& out, std::vector<std::string>* messages) {
    out = {};
    std::string file;
    int index = 0;
    if (!match_font_file(font, file, index, messages)) return false;
    ThreadFaces& t = thread_faces;
    if (!t.library && !t.library_failed) t.library_failed = FT_Init_FreeType(&t.library) != 0;
    if (t.library_failed) {
        if (messages) messages->push_back("Can't initialize freetype library, text() objects will not be rendered");
        return false;
    }
    for (size_t i = 0; i < t.entries.size(); ++i) {
        if (t.entries[i].file == file && t.entries[i].index == index) {
            std::rotate(t.entries.begin() + i, t.entries.begin() + i + 1, t.entries.end());
            out = t.entries.back().face;
            return true;
        }
    }
    FontFace opened;
    if (!open_face(t, font, file, index, opened, messages)) return false;
    if (t.entries.size() >= static_cast<size_t>(kThreadFaces)) {
        ThreadFaces::close(t.entries.front().face);
        t.entries.erase(t.entries.begin());
    }
    t.entries.push_back({file, index, opened});
    out = opened;
    return true;
}

std::vector<std::string> openscad_font_folders() { return extra_font_folders(); }

}  // namespace csgray::geometry
