// waterline-cli: batch front end. Sub-commands live in cmd_<name>.cpp.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>

#include "app/cli/command_registry.hpp"
#include "core/common/error.hpp"
#include "core/common/version.hpp"

int main(int argc, char** argv) {
  using namespace wl::cli;
  CLI::App app{"waterline-cli: rebuild partially submerged marine structures from LiDAR and sonar"};
  app.set_version_flag("--version", std::string("waterline-cli ") + wl::kVersion);
  app.require_subcommand(1);
  std::map<CLI::App*, Runner> runners;
  for (const auto& c : commands()) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    sub->set_version_flag("--version", std::string("waterline-cli ") + wl::kVersion);
    runners[sub] = c.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kOk : kUsage;
  }
  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
    return kUsage;
  } catch (const wl::InputError& e) {
    std::cerr << "waterline-cli: bad input: " << e.what() << "\n";
    return kBadInput;
  } catch (const wl::UsageError& e) {
    std::cerr << "waterline-cli: " << e.what() << "\n";
    return kUsage;
  } catch (const wl::CancelledError&) {
    std::cerr << "waterline-cli: cancelled\n";
    // A cancelled PCL Poisson solve cannot be interrupted and may still run on its own
    // thread (core/surface/poisson.hpp), using PCL's static allocators: leave without
    // running static destructors under it (that crashed with SIGSEGV instead of exit 4).
    std::cout.flush();
    std::fflush(nullptr);
    std::_Exit(kFailed);
  } catch (const std::exception& e) {
    std::cerr << "waterline-cli: failed: " << e.what() << "\n";
    return kFailed;
  }
}
