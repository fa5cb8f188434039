// Key presses written as text ("ctrl+4", "?", "f"), for `view --keys` (scripted runs and tests
// press the same keys a user would) and for the key help. No GLFW types here: the codes are
// GLFW's numbers, so the CLI can check a script before a window opens.
#pragma once
#include <string>
#include <vector>

#include "core/status.h"

namespace csgray::viewer {

struct KeyPress {
    int key = -1;           // a GLFW key code, or -1 for a character
    int mods = 0;           // GLFW modifier bits
    unsigned codepoint = 0; // a typed character ('?'), delivered as text rather than a key
};

// A comma-separated list: each item is [ctrl+][shift+][alt+] and one of a-z, 0-9, [, ], esc,
// or the character ?.
Status parse_keys(const std::string& text, std::vector<KeyPress>& out);

}  // namespace csgray::viewer
