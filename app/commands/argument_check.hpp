#pragma once
// Unknown subcommands and options named, with a suggestion, before CLI11 parses: CLI11 alone
// answers `mrm-ftc simulat f.yaml` with "A subcommand is required" and
// `mrm-ftc simulate f.yaml --output D` with "--out is required", naming neither mistake.
#include <CLI/CLI.hpp>
#include <string>

namespace mrm::app {

// The message for the first argument of argv that names no subcommand of `root` (where a
// subcommand is expected) or no option of the command it follows; "" when there is none. Values
// of options, positionals (after the subcommand) and everything after `--` are not checked.
std::string unknown_argument(const CLI::App& root, int argc, const char* const* argv);

}  // namespace mrm::app
