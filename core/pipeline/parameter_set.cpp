#include "core/pipeline/parameter_set.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"

namespace wl {
namespace {

using nlohmann::json;

// A value as the user wrote it: JSON, except that a non-finite number (which JSON cannot
// hold, and dump() would print as null) reads nan, inf or -inf.
std::string shown(const json& v) {
  if (v.is_number_float() && !std::isfinite(v.get<double>())) {
    const double d = v.get<double>();
    return std::isnan(d) ? "nan" : (d > 0 ? "inf" : "-inf");
  }
  if (!v.is_array()) return v.dump();
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ',';
    out += shown(v[i]);
  }
  return out + "]";
}

[[noreturn]] void bad(const ParamSpec& s, const json& v, const std::string& why) {
  throw UsageError("parameter " + s.key + " (" + s.flag() + ") = " + shown(v) + ": " + why +
                   "; allowed: " + paramRangeText(s));
}

double checkNumber(const ParamSpec& s, const json& whole, const json& v) {
  if (!v.is_number()) bad(s, whole, "not a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) bad(s, whole, "not finite");
  if (d < s.min || d > s.max) bad(s, whole, "out of range");
  return d;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == ',' || c == ' ' || c == ';') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

json parseNumberText(const ParamSpec& s, const std::string& text) {
  std::size_t used = 0;
  double d = 0;
  try {
    d = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) bad(s, json(text), "not a number");
  return json(d);
}

}  // namespace

json validateParameter(const ParamSpec& s, const json& v) {
  switch (s.type) {
    case ParamType::Bool:
      if (!v.is_boolean()) bad(s, v, "not true/false");
      return v;
    case ParamType::Int: {
      const double d = checkNumber(s, v, v);
      if (std::floor(d) != d) bad(s, v, "not an integer");
      return json(static_cast<std::int64_t>(d));
    }
    case ParamType::Double:
      return json(checkNumber(s, v, v));
    case ParamType::Choice: {
      if (!v.is_string()) bad(s, v, "not a name");
      for (const auto& c : s.choices)
        if (c == v.get<std::string>()) return v;
      bad(s, v, "unknown choice");
    }
    case ParamType::Vec3: {
      if (!v.is_array() || v.size() != 3) bad(s, v, "needs 3 numbers");
      json out = json::array();
      for (const auto& e : v) out.push_back(checkNumber(s, v, e));
      return out;
    }
    case ParamType::DoubleList: {
      if (!v.is_array() || v.empty()) bad(s, v, "needs a non-empty list of numbers");
      json out = json::array();
      for (const auto& e : v) out.push_back(checkNumber(s, v, e));
      return out;
    }
    case ParamType::String:
      if (!v.is_string()) bad(s, v, "not a text");
      return v;
  }
  bad(s, v, "unknown type");
}

ParameterSet::ParameterSet() {
  for (const auto& s : parameterTable()) values_[s.key] = s.default_value;
}

void ParameterSet::set(const std::string& key, const json& value) {
  const ParamSpec& s = parameterSpec(key);
  values_[key] = validateParameter(s, value);
  explicit_.insert(key);
}

void ParameterSet::reset(const std::string& key) {
  values_[key] = parameterSpec(key).default_value;
  explicit_.erase(key);
}

void ParameterSet::setFromText(const std::string& key, const std::string& text) {
  const ParamSpec& s = parameterSpec(key);
  switch (s.type) {
    case ParamType::Bool:
      if (text == "true" || text == "1" || text == "on" || text == "yes") return set(key, true);
      if (text == "false" || text == "0" || text == "off" || text == "no") return set(key, false);
      bad(s, json(text), "not true/false");
    case ParamType::Int:
    case ParamType::Double:
      return set(key, parseNumberText(s, text));
    case ParamType::Choice:
    case ParamType::String:
      return set(key, json(text));
    case ParamType::Vec3:
    case ParamType::DoubleList: {
      json arr = json::array();
      for (const auto& part : splitList(text)) arr.push_back(parseNumberText(s, part));
      return set(key, arr);
    }
  }
}

const json& ParameterSet::value(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) parameterSpec(key);  // throws UsageError
  return it->second;
}

double ParameterSet::getDouble(const std::string& key) const { return value(key).get<double>(); }
int ParameterSet::getInt(const std::string& key) const { return value(key).get<int>(); }
bool ParameterSet::getBool(const std::string& key) const { return value(key).get<bool>(); }
std::string ParameterSet::getString(const std::string& key) const {
  return value(key).get<std::string>();
}
Eigen::Vector3d ParameterSet::getVec3(const std::string& key) const {
  const json& v = value(key);
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}
std::vector<double> ParameterSet::getList(const std::string& key) const {
  return value(key).get<std::vector<double>>();
}

json ParameterSet::toJson() const {
  json j = json::object();
  for (const auto& s : parameterTable()) j[s.key] = values_.at(s.key);
  return j;
}

void ParameterSet::mergeJson(const json& j_in, const std::string& origin) {
  const json& j = (j_in.is_object() && j_in.contains("parameters")) ? j_in["parameters"] : j_in;
  if (!j.is_object()) throw UsageError(origin + ": parameters must be a JSON object");
  for (const auto& [key, v] : j.items()) {
    if (!findParameterSpec(key))
      throw UsageError(origin + ": unknown parameter '" + key +
                       "' (waterline-cli reconstruct --help-params lists them)");
    try {
      set(key, v);
    } catch (const UsageError& e) {
      throw UsageError(origin + ": " + e.what());
    }
  }
}

ParameterSet ParameterSet::fromJson(const json& j, const std::string& origin) {
  ParameterSet p;
  p.mergeJson(j, origin);
  return p;
}

void ParameterSet::mergeConfigFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open the config file");
  std::stringstream ss;
  ss << in.rdbuf();
  const json j = parseJsonText(file, ss.str());
  mergeJson(j, file.string());
}

std::uint64_t ParameterSet::hashOfStages(const std::set<std::string>& stages) const {
  json j = json::object();
  for (const auto& s : parameterTable())
    if (stages.count(s.stage)) j[s.key] = values_.at(s.key);
  return fnv1a64(j.dump());
}

std::uint64_t fnv1a64(const std::string& bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace wl
