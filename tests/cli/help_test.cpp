// Help, --version, mistyped commands and exit codes, checked against the tables the code uses
// (pipeline's formats and backends, cli's command list and exit codes), so help cannot drift.
#include <gtest/gtest.h>

#include <string>

#include "cli/app.h"
#include "cli/exit_codes.h"
#include "pipeline/backends.h"
#include "pipeline/input_formats.h"
#include "pipeline/save_model.h"
#include "test_helpers.h"

namespace csgray {
namespace {

std::string help_of(const std::string& command) {
    std::string out;
    int rc = test::run_command(test::csgray_binary() + " " + command + " --help 2>&1", &out);
    EXPECT_EQ(rc, 0) << command << ": " << out;
    return out;
}

// CLI11's own validator texts, which mean nothing to a user.
void expect_plain_choices(const std::string& help, const std::string& command) {
    EXPECT_EQ(help.find("ENUM"), std::string::npos) << command << ":\n" << help;
    EXPECT_EQ(help.find("->"), std::string::npos) << command << ":\n" << help;
    EXPECT_EQ(help.find("IsMember"), std::string::npos) << command << ":\n" << help;
}

TEST(CliHelp, EveryCommandListsEveryInputFormat) {
    for (const std::string command : {"render", "view", "compare", "convert", "info", "bench"}) {
        const std::string help = help_of(command);
        for (const pipeline::InputFormat& f : pipeline::input_formats())
            EXPECT_NE(help.find(f.extension), std::string::npos) << command << " --help lacks " << f.extension << ":\n" << help;
        expect_plain_choices(help, command);
        EXPECT_NE(help.find("Usage: csgray " + command), std::string::npos) << help;
    }
}

TEST(CliHelp, RendererFlagsListEveryBackend) {
    for (const std::string command : {"render", "bench", "compare"}) {
        const std::string help = help_of(command);
        for (const pipeline::Backend& b : pipeline::backends())
            EXPECT_NE(help.find(b.name + ": " + b.summary.substr(0, 20)), std::string::npos)
                << command << " --help lacks backend " << b.name << ":\n" << help;
    }
}

TEST(CliHelp, WritersListEveryOutputFormat) {
    for (const std::string command : {"convert", "scene"}) {
        const std::string help = help_of(command);
        for (const pipeline::OutputFormat& f : pipeline::output_formats())
            EXPECT_NE(help.find(f.extension), std::string::npos) << command << " lacks " << f.extension << ":\n" << help;
        expect_plain_choices(help, command);
    }
    const std::string help = help_of("convert");
    for (const pipeline::OutputFormat& f : pipeline::output_formats())
        EXPECT_NE(help.find(f.name), std::string::npos) << f.name << ":\n" << help;
}

TEST(CliHelp, TopLevelHelpListsCommandsAndExitCodes) {
    std::string out;
    ASSERT_EQ(test::run_command(test::csgray_binary() + " --help 2>&1", &out), 0) << out;
    EXPECT_NE(out.find("Usage: csgray"), std::string::npos) << out;
    for (const std::string& command : cli::command_names()) EXPECT_NE(out.find(command), std::string::npos) << command;
    for (const cli::ExitCodeRow& row : cli::exit_code_table())
        EXPECT_NE(out.find(std::to_string(row.code) + "  " + row.meaning), std::string::npos) << row.meaning << "\n" << out;
}

TEST(CliHelp, VersionPrintsTheVersion) {
    std::string out;
    // Standard output alone, worded as openscad's "OpenSCAD version 2021.01".
    ASSERT_EQ(test::run_command("(" + test::csgray_binary() + " --version 2>/dev/null)", &out), cli::kExitOk) << out;
    EXPECT_EQ(out.rfind("csgray version ", 0), 0u) << out;
    EXPECT_NE(out.find_first_of("0123456789"), std::string::npos) << out;
}

TEST(CliHelp, MistypedCommandSuggestsTheNearestOne) {
    std::string out;
    EXPECT_EQ(test::run_command(test::csgray_binary() + " rendr model.csg 2>&1", &out), cli::kExitUsage) << out;
    EXPECT_NE(out.find("unknown command 'rendr'"), std::string::npos) << out;
    EXPECT_NE(out.find("did you mean 'render'"), std::string::npos) << out;
    EXPECT_EQ(test::run_command(test::csgray_binary() + " --max-nodes 5 comapre a.csg 2>&1", &out), cli::kExitUsage) << out;
    EXPECT_NE(out.find("did you mean 'compare'"), std::string::npos) << out;
    EXPECT_EQ(test::run_command(test::csgray_binary() + " xyzzy 2>&1", &out), cli::kExitUsage) << out;
    EXPECT_EQ(out.find("did you mean"), std::string::npos) << out;
}

TEST(CliHelp, NearestCommandIsWithinTwoEdits) {
    EXPECT_EQ(cli::nearest_command("rendre"), "render");
    EXPECT_EQ(cli::nearest_command("conver"), "convert");
    EXPECT_EQ(cli::nearest_command("vew"), "view");
    EXPECT_EQ(cli::nearest_command("ben"), "bench");
    EXPECT_EQ(cli::nearest_command("qqqqqq"), "");
}

TEST(CliExitCodes, UsageErrorsAndFailuresAreToldApart) {
    test::TempDir dir;
    test::write_file(dir.file("broken.csg"), "cube(size = [1, 1, 1]\n");
    std::string out;
    const std::string bin = test::csgray_binary();
    EXPECT_EQ(test::run_command(bin + " render " + dir.file("broken.csg") + " --no-such-flag 2>&1", &out), cli::kExitUsage) << out;
    EXPECT_EQ(test::run_command(bin + " render " + dir.file("broken.csg") + " --size 2>&1", &out), cli::kExitUsage) << out;
    EXPECT_EQ(test::run_command(bin + " render " + dir.file("broken.csg") + " --renderer nonesuch -o x.png 2>&1", &out),
              cli::kExitUsage)
        << out;
    EXPECT_NE(out.find("one of: cpu, oracle, gpu, mesh, openscad"), std::string::npos) << out;
    // Checked by the command rather than CLI11, still the command line's fault.
    EXPECT_EQ(test::run_command(bin + " render " + dir.file("broken.csg") + " --size 10 -o x.png 2>&1", &out), cli::kExitUsage) << out;
    EXPECT_EQ(test::run_command(bin + " compare " + dir.file("broken.csg") + " --renderers cpu,nonesuch 2>&1", &out),
              cli::kExitUsage)
        << out;
    EXPECT_EQ(test::run_command(bin + " bench " + dir.file("broken.csg") + " --renderer mesh --animate 2>&1", &out),
              cli::kExitUsage)
        << out;
    EXPECT_NE(out.find("moves objects"), std::string::npos) << out;
    EXPECT_EQ(test::run_command(bin + " render " + dir.file("broken.csg") + " -o " + dir.file("x.png") + " 2>&1", &out),
              cli::kExitFailure)
        << out;
    EXPECT_NE(out.find("broken.csg:"), std::string::npos) << out;
    EXPECT_EQ(test::run_command(bin + " info " + dir.file("missing.csg") + " 2>&1", &out), cli::kExitFailure) << out;
    EXPECT_EQ(test::run_command(bin + " 2>&1", &out), cli::kExitUsage) << out;
}

// README's exit-code table is the code's, row for row.
TEST(CliExitCodes, ReadmeTableIsTheCodes) {
    const std::string readme = test::read_file(test::source_path("README.md"));
    for (const cli::ExitCodeRow& row : cli::exit_code_table())
        EXPECT_NE(readme.find("| " + std::to_string(row.code) + " | " + row.meaning + " |"), std::string::npos)
            << "README.md lacks the row for exit code " << row.code << ": " << row.meaning;
}

}  // namespace
}  // namespace csgray
