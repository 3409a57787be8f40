// Each sub-command of the `arches` CLI lives in its own cmd_*.cpp and registers
// itself on the CLI11 app from main.cpp.
#pragma once

#include <string>
#include <utility>

#include <CLI/CLI.hpp>

namespace arches {
struct PointAnalysisDef;
}

namespace arches::cli {

/// A command that ends with its own exit code and one line on stderr (e.g. a
/// run stopped by SIGINT exits 130 after printing how to resume it).
struct ExitWith {
    int code;
    std::string message;
    ExitWith(int c, std::string m) : code(c), message(std::move(m)) {}
};

void add_model_command(CLI::App& app);
void add_deposit_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_validate_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_analyze_command(CLI::App& app);
void add_merge_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_status_command(CLI::App& app);
/// Options of the arch/force/stress analysis (cmd_analyze.cpp), shared by run and analyze.
void add_analysis_options(CLI::App* cmd, PointAnalysisDef& def);

}  // namespace arches::cli
