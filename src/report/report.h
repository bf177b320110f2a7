// src/report/report.h: `categorize report RUN_DIR`: claims, tables and figures in RUN_DIR/report/.
#pragma once
#include <filesystem>
#include <string>

namespace categorize::report {

// Writes RUN_DIR/report/report.md and the figures; prints the claims table; returns the exit code.
int write_report(const std::filesystem::path& run_dir, const std::string& format, bool quiet);

}  // namespace categorize::report
