#pragma once
// metrics.json of `waterline-cli evaluate`: exactly the keys of docs/contract.md at the top
// level (null where a figure could not be measured), plus one `details` object with the
// supporting figures (docs/metrics.md lists every key).
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/eval/evaluation.hpp"

namespace wl {

nlohmann::json metricsJson(const Evaluation& ev);
// Atomic (temporary file, then rename).
void writeMetricsJson(const std::filesystem::path& file, const Evaluation& ev);

}  // namespace wl
