#include "gpu_renderer/viewer/key_script.h"

#include <cctype>
#include <sstream>

#include "gpu_renderer/viewer/glfw_window.h"

namespace csgray::viewer {

namespace {

Status bad(const std::string& item, const std::string& why) {
    return Status::error({}, "--keys: '" + item + "': " + why +
                                 " (expected e.g. ctrl+4,?,f: [ctrl+][shift+][alt+] and a-z, 0-9, [, ], esc or ?)");
}

}  // namespace

Status parse_keys(const std::string& text, std::vector<KeyPress>& out) {
    out.clear();
    std::stringstream items(text);
    std::string item;
    while (std::getline(items, item, ',')) {
        KeyPress k;
        std::string rest = item;
        for (std::string lower;;) {
            lower.clear();
            for (char c : rest) lower += char(std::tolower(static_cast<unsigned char>(c)));
            auto take = [&](const char* prefix, int bit) {
                std::string p(prefix);
                if (lower.size() <= p.size() || lower.compare(0, p.size(), p) != 0) return false;
                k.mods |= bit;
                rest = rest.substr(p.size());
                return true;
            };
            if (!take("ctrl+", GLFW_MOD_CONTROL) && !take("shift+", GLFW_MOD_SHIFT) && !take("alt+", GLFW_MOD_ALT)) {
                rest = lower;
                break;
            }
        }
        if (rest == "esc") k.key = GLFW_KEY_ESCAPE;
        else if (rest.size() != 1) return bad(item, rest.empty() ? "no key" : "unknown key '" + rest + "'");
        else if (rest[0] >= 'a' && rest[0] <= 'z') k.key = GLFW_KEY_A + (rest[0] - 'a');
        else if (rest[0] >= '0' && rest[0] <= '9') k.key = GLFW_KEY_0 + (rest[0] - '0');
        else if (rest[0] == '[') k.key = GLFW_KEY_LEFT_BRACKET;
        else if (rest[0] == ']') k.key = GLFW_KEY_RIGHT_BRACKET;
        else if (rest[0] == '?' && k.mods == 0) k.codepoint = '?';
        else return bad(item, "unknown key '" + rest + "'");
        out.push_back(k);
    }
    if (out.empty()) return Status::error({}, "--keys: no keys given");
    return Status::success();
}

}  // namespace csgray::viewer
