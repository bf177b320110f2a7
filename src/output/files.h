// src/output/files.h: writing results safely: atomic files, CSV fragments, JSON strings.
// Knows nothing of physics or models.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace categorize::output {

// Writes `text` to `path` atomically: a temporary file in the same folder, flushed, then renamed.
// Throws std::runtime_error naming the path on failure.
void write_atomic(const std::filesystem::path& path, std::string_view text);
std::string read_file(const std::filesystem::path& path);  // throws std::runtime_error naming the path

// Splits CSV text (no quoting inside fields except a quoted last field) into rows of fields.
std::vector<std::vector<std::string>> parse_csv(std::string_view text);
std::string csv_quote(std::string_view field);  // quotes a field if it holds a comma or quote
std::string json_string(std::string_view s);    // "..." with JSON escapes

}  // namespace categorize::output
