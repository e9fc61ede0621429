// Each puppet-train subcommand lives in its own file: add_<name>(app, exit_code) adds it to
// the CLI and sets exit_code when it runs. Errors are thrown (FormatError, std::exception)
// and reported by main with the program's name.
#pragma once

#include <CLI/CLI.hpp>

namespace puppet::trainer::cli {

void add_inspect(CLI::App& app, int& exit_code);
void add_convert(CLI::App& app, int& exit_code);
void add_match(CLI::App& app, int& exit_code);
void add_fit(CLI::App& app, int& exit_code);
void add_eval(CLI::App& app, int& exit_code);
void add_render(CLI::App& app, int& exit_code);
void add_tracker(CLI::App& app, int& exit_code);

}  // namespace puppet::trainer::cli
