// Small text helpers for the tables' names and messages, shared by the pipeline and the CLI.
#pragma once
#include <string>
#include <vector>

namespace csgray::pipeline {

std::string lower(std::string s);

// ".csg" for "x/Y.CSG"; empty without an extension.
std::string lower_extension(const std::string& path);

// "a, b, c".
std::string joined(const std::vector<std::string>& items, const std::string& separator = ", ");

}  // namespace csgray::pipeline
