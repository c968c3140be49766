#pragma once
// Values of the parameter table (parameter_table.hpp), by key. Starts at the defaults;
// every set() is validated against the table (type, range, choices) and throws
// wl::UsageError naming the parameter, its flag and its range when the value is impossible.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/pipeline/parameter_table.hpp"

namespace wl {

class ParameterSet {
 public:
  ParameterSet();  // all defaults

  // Validated assignment. `text` variants parse a CLI string ("0.3", "true", "1,2,3").
  void set(const std::string& key, const nlohmann::json& value);
  void setFromText(const std::string& key, const std::string& text);
  bool isSet(const std::string& key) const { return explicit_.count(key) != 0; }
  // Back to the table's default, as if never set (the input's default applies again:
  // effectiveParameters' sonar extrinsics).
  void reset(const std::string& key);

  const nlohmann::json& value(const std::string& key) const;
  double getDouble(const std::string& key) const;
  int getInt(const std::string& key) const;
  bool getBool(const std::string& key) const;
  std::string getString(const std::string& key) const;  // Choice
  Eigen::Vector3d getVec3(const std::string& key) const;
  std::vector<double> getList(const std::string& key) const;

  // {"cell_size_m": 0.18, ...}, every key.
  nlohmann::json toJson() const;
  // Accepts a flat object or {"parameters": {...}}; unknown keys and bad values throw
  // wl::UsageError naming `origin` (a file name or "project").
  void mergeJson(const nlohmann::json& j, const std::string& origin = "config");
  static ParameterSet fromJson(const nlohmann::json& j, const std::string& origin = "config");
  // Reads a JSON config file: wl::InputError when it is not JSON, UsageError for bad values.
  void mergeConfigFile(const std::filesystem::path& file);

  // FNV-1a 64 of the canonical JSON of the parameters whose stage is in `stages`.
  std::uint64_t hashOfStages(const std::set<std::string>& stages) const;

 private:
  std::map<std::string, nlohmann::json> values_;
  std::set<std::string> explicit_;
};

// Validates value against spec and returns it normalised (ints as ints, etc.).
nlohmann::json validateParameter(const ParamSpec& spec, const nlohmann::json& value);

std::uint64_t fnv1a64(const std::string& bytes, std::uint64_t seed = 0xcbf29ce484222325ull);
std::string hex64(std::uint64_t v);

}  // namespace wl
