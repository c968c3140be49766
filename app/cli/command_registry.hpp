#pragma once
// Sub-commands of waterline-cli register themselves from their own cmd_<name>.cpp:
//
//   namespace { const bool registered = wl::cli::registerCommand({
//       "info", "What a mission or scan folder holds",
//       [](CLI::App& sub) -> wl::cli::Runner {
//         auto opt = std::make_shared<Options>();
//         sub.add_option("input", opt->input, "...")->required();
//         return [opt] { ...; return 0; };   // exit code
//       }}); }
//
// Exit codes (docs/contract.md): 0 success, 2 bad usage, 3 bad input data, 4 pipeline
// failed or cancelled. Throw wl::UsageError / wl::InputError / wl::CancelledError /
// wl::Error and main() maps them.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/common/progress.hpp"

namespace wl::cli {

using Runner = std::function<int()>;

struct Command {
  std::string name;
  std::string description;
  std::function<Runner(CLI::App& sub)> setup;
};

bool registerCommand(Command command);
const std::vector<Command>& commands();

// The process-wide progress sink: a bar on a TTY, plain lines otherwise; SIGINT
// (Ctrl-C) cancels it. Long jobs pass it down to core.
Progress& progress();

// One line on stderr when third-party libraries printed during the job: how many lines
// were kept out of the terminal and the file that holds them (nothing when none).
void reportThirdPartyLog(const std::filesystem::path& log_file);

enum ExitCode : int { kOk = 0, kUsage = 2, kBadInput = 3, kFailed = 4 };

}  // namespace wl::cli
