// Running `csgray view` in tests: under a virtual X server (xvfb-run, Mesa llvmpipe behind
// GLX), and reading the screenshots it writes.
#pragma once
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "gpu_test_support.h"
#include "test_helpers.h"

namespace csgray::test {

struct Rgb {
    int r, g, b;
};

inline bool read_png_rgb(const std::string& path, int& w, int& h, std::vector<Rgb>& out) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    // libpng's simplified reader: any PNG to 8-bit RGB.
    if (!png_image_begin_read_from_file(&image, path.c_str())) return false;
    image.format = PNG_FORMAT_RGB;
    std::vector<png_byte> bytes(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, bytes.data(), 0, nullptr)) return false;
    w = int(image.width), h = int(image.height);
    out.resize(size_t(w) * h);
    for (size_t i = 0; i < out.size(); ++i) out[i] = {bytes[3 * i], bytes[3 * i + 1], bytes[3 * i + 2]};
    return true;
}

// The headless X server: empty when xvfb-run is missing (tools/bootstrap.sh installs it).
// `xvfb-run -a` races when ctest starts two at once (both probe the same free display), so each
// test process takes its own display number from its pid, and a clash retries with another.
inline std::string xvfb_prefix(int attempt = 0) {
    if (run_command("command -v xvfb-run") != 0) return "";
    int display = 100 + int((unsigned(getpid()) * 7u + unsigned(attempt) * 131u) % 5000u);
    return "xvfb-run -n " + std::to_string(display) + " -s '-screen 0 1024x768x24' ";
}

inline int run_under_xvfb(const std::string& command, std::string* out) {
    int rc = 0;
    for (int attempt = 0; attempt < 3; ++attempt) {
        rc = run_command(xvfb_prefix(attempt) + command, out);
        if (out->find("Xvfb failed to start") == std::string::npos) break;
    }
    return rc;
}

}  // namespace csgray::test

#define SKIP_WITHOUT_XVFB()                                                                   \
    do {                                                                                      \
        CSGRAY_SKIP_WITHOUT_GPU();                                                            \
        if (::csgray::test::xvfb_prefix().empty()) GTEST_SKIP() << "xvfb-run not installed (apt-get install xvfb xauth)"; \
    } while (0)
