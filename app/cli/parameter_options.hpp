#pragma once
// CLI flags generated from the one parameter table (core/pipeline/parameter_table.hpp):
// every row becomes an option named after its key (--cell-size-m, --icp-max-iterations),
// also reachable by the row's older aliases (--cell-size), whose help shows unit, range,
// default and the aliases. Values are validated by ParameterSet::setFromText,
// which throws wl::UsageError naming the parameter and its range (exit code 2).
#include <CLI/CLI.hpp>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>

#include "core/pipeline/parameter_set.hpp"
#include "core/pipeline/parameter_table.hpp"

namespace wl::cli {

struct ParameterOptions {
  std::map<std::string, std::string> raw;  // key -> text given on the command line
  std::string config;                      // --config FILE.json

  // `base` (the defaults, or a project's parameters), then the config file, then the flags.
  ParameterSet resolve(ParameterSet p = {}) const {
    if (!config.empty()) p.mergeConfigFile(config);
    for (const auto& [key, text] : raw) p.setFromText(key, text);
    return p;
  }
};

inline std::string parameterHelp(const ParamSpec& s) {
  std::ostringstream o;
  o << s.label << " - " << s.help << " [" << paramRangeText(s) << ", default "
    << s.default_value.dump() << "; invalidates " << s.stage;
  for (std::size_t i = 0; i < s.aliases.size(); ++i) o << (i ? ", " : "; alias ") << s.aliases[i];
  o << "]";
  return o.str();
}

// CLI11's option name: the flag, then the aliases ("--cell-size-m,--cell-size").
inline std::string optionNames(const ParamSpec& s) {
  std::string names = s.flag();
  for (const auto& a : s.aliases) names += "," + a;
  return names;
}

// Adds one option per table row except those in `skip`.
inline std::shared_ptr<ParameterOptions> addParameterOptions(
    CLI::App& app, const std::set<std::string>& skip = {}) {
  auto po = std::make_shared<ParameterOptions>();
  app.add_option("--config", po->config, "JSON file of parameters ({\"cell_size_m\": 0.3, ...})")
      ->group("Parameters");
  for (const auto& s : parameterTable()) {
    if (skip.count(s.key)) continue;
    const std::string key = s.key;
    app.add_option_function<std::string>(
           optionNames(s), [po, key](const std::string& v) { po->raw[key] = v; }, parameterHelp(s))
        ->group(s.group.empty() ? "Parameters" : s.group);
  }
  return po;
}

}  // namespace wl::cli
