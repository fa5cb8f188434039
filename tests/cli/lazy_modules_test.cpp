// OCCT and VTK are opened on first use (core/module_loader.h): a command that needs neither must
// not map their libraries, one that needs them must, and a module that cannot be opened is an
// error naming its file and dlerror()'s reason, with no output file and no crash. What ld.so
// loaded is read from its own LD_DEBUG=files trace of the real csgray binary.
#include <gtest/gtest.h>

#include <filesystem>

#include "test_helpers.h"

namespace csgray {
namespace {

namespace fs = std::filesystem;

// `csgray args` under LD_DEBUG=files; the trace goes to stderr, which run_command captures.
int traced(const std::string& args, std::string& out, const std::string& env = "") {
    return test::run_command(env + " LD_DEBUG=files " + test::csgray_binary() + " " + args, &out);
}

bool loaded(const std::string& trace, const std::string& library) {
    return trace.find("file=" + library) != std::string::npos || trace.find("/" + library) != std::string::npos;
}

const char* kOcctLibs[] = {"libcsgray_occt.so", "libTKernel.so", "libTKBRep.so", "libTKMesh.so"};
const char* kVtkLibs[] = {"libcsgray_vtp.so", "libvtkCommonCore", "libvtkIOXML"};

TEST(LazyModules, PlainCsgRenderAndStlConvertMapNeitherOcctNorVtk) {
    test::TempDir dir;
    const std::string csg = test::source_path("examples/openscad/example001.csg");
    std::string out;
    ASSERT_EQ(traced("render " + csg + " -o " + dir.file("a.png") + " --size 32x24", out), 0) << out;
    ASSERT_TRUE(fs::exists(dir.file("a.png")));
    ASSERT_TRUE(loaded(out, "libc.so.6")) << "no LD_DEBUG trace to read:\n" << out.substr(0, 2000);
    for (const char* lib : kOcctLibs) EXPECT_FALSE(loaded(out, lib)) << lib << " mapped by a plain render";
    for (const char* lib : kVtkLibs) EXPECT_FALSE(loaded(out, lib)) << lib << " mapped by a plain render";
    ASSERT_EQ(traced("convert " + csg + " " + dir.file("a.stl"), out), 0) << out;
    for (const char* lib : kOcctLibs) EXPECT_FALSE(loaded(out, lib)) << lib << " mapped by an STL convert";
    for (const char* lib : kVtkLibs) EXPECT_FALSE(loaded(out, lib)) << lib << " mapped by an STL convert";
}

// The other side, so the check above can fail: the commands that need a module do map it.
TEST(LazyModules, VtpOutputAndBrepReadingMapTheirModule) {
    test::TempDir dir;
    std::string out;
    ASSERT_EQ(traced("convert " + test::source_path("examples/openscad/example001.csg") + " " + dir.file("a.vtp"), out), 0)
        << out;
    for (const char* lib : kVtkLibs) EXPECT_TRUE(loaded(out, lib)) << lib << " not mapped by a .vtp convert";
    for (const char* lib : kOcctLibs) EXPECT_FALSE(loaded(out, lib)) << lib << " mapped by a .vtp convert";
    // --no-cache: a tessellation kept from an earlier run would need no OCCT.
    ASSERT_EQ(traced("convert --no-cache " + test::source_path("tests/importers/freecad/fixtures/breps.FCStd") + " " +
                         dir.file("b.stl"),
                     out),
              0)
        << out;
    for (const char* lib : kOcctLibs) EXPECT_TRUE(loaded(out, lib)) << lib << " not mapped reading BReps";
    for (const char* lib : kVtkLibs) EXPECT_FALSE(loaded(out, lib)) << lib << " mapped reading BReps";
}

TEST(LazyModules, MissingModuleIsAnErrorNamingItsFile) {
    test::TempDir dir;
    const std::string env = "CSGRAY_MODULE_DIR=" + dir.path();
    std::string out;
    EXPECT_NE(test::run_command(env + " " + test::csgray_binary() + " convert " +
                                    test::source_path("examples/openscad/example001.csg") + " " + dir.file("a.vtp"),
                                &out),
              0);
    EXPECT_NE(out.find(dir.file("libcsgray_vtp.so") + ": cannot open shared object file"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(dir.file("a.vtp")));
    EXPECT_NE(test::run_command(env + " " + test::csgray_binary() + " convert --no-cache " +
                                    test::source_path("tests/importers/freecad/fixtures/breps.FCStd") + " " +
                                    dir.file("b.stl"),
                                &out),
              0);
    EXPECT_NE(out.find("cannot load csgray's module " + dir.file("libcsgray_occt.so")), std::string::npos) << out;
    EXPECT_EQ(out.find("crash"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(dir.file("b.stl")));
}

// A file of that name that is no shared object: dlopen's reason, not a crash.
TEST(LazyModules, BrokenModuleIsAnErrorWithDlopensReason) {
    test::TempDir dir;
    test::write_file(dir.file("libcsgray_vtp.so"), "not an ELF file\n");
    std::string out;
    const int rc = test::run_command("CSGRAY_MODULE_DIR=" + dir.path() + " " + test::csgray_binary() + " convert " +
                                         test::source_path("examples/openscad/example001.csg") + " " + dir.file("a.vtp"),
                                     &out);
    EXPECT_EQ(rc, 2) << out;
    EXPECT_NE(out.find("cannot load csgray's module " + dir.file("libcsgray_vtp.so")), std::string::npos) << out;
    EXPECT_TRUE(out.find("invalid ELF header") != std::string::npos || out.find("file too short") != std::string::npos)
        << out;
    EXPECT_FALSE(fs::exists(dir.file("a.vtp")));
}

}  // namespace
}  // namespace csgray
