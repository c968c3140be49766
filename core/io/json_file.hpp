#pragma once
// Whole-file JSON reading and atomic writing (stage records, report.json, results).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>

namespace wl {

// Parses the file; wl::InputError naming the file (and the byte offset of a syntax error)
// when it cannot be opened or is not JSON.
nlohmann::json readJsonFile(const std::filesystem::path& file);
// Parses text as the content of the file `name` (the same errors as readJsonFile).
nlohmann::json parseJsonText(const std::filesystem::path& name, std::string_view text);
// Writes j (indent 1) to a temporary file and renames it over `file`.
void writeJsonFile(const std::filesystem::path& file, const nlohmann::json& j);

}  // namespace wl
