// waterline-cli project create INPUT --out FILE.wlproj [--set KEY=VALUE ...] [--mode M]
//   [--result DIR]: a project file (docs/formats.md "Project file") on a mission or scan
//   folder with every parameter of the table, the given ones changed (validated: an
//   unknown key or impossible value is exit 2).
// waterline-cli project show FILE.wlproj [--json]: what a project holds; --json prints it
//   as this build's version of the file, paths absolute.
// A damaged project file, or one of a version this build does not know, is exit 3.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/command_registry.hpp"
#include "core/common/error.hpp"
#include "core/io/read_cloud.hpp"
#include "core/pipeline/parameter_set.hpp"
#include "core/project/project_file.hpp"

namespace {

namespace fs = std::filesystem;

struct CreateOptions {
  std::string input, out, mode = "offline", result;
  std::vector<std::string> sets;
};

struct ShowOptions {
  std::string file;
  bool json = false;
};

// KEY=VALUE pairs over the defaults; each key from the table, each value validated.
wl::ParameterSet parseSets(const std::vector<std::string>& sets) {
  wl::ParameterSet p;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw wl::UsageError("--set wants KEY=VALUE (a key of the parameter table), not '" + s + "'");
    const std::string key = s.substr(0, eq);
    if (!wl::findParameterSpec(key))
      throw wl::UsageError("--set " + s + ": unknown parameter '" + key +
                           "' (waterline-cli reconstruct --help-params lists them)");
    p.setFromText(key, s.substr(eq + 1));
  }
  return p;
}

int create(const CreateOptions& o) {
  const fs::path out = o.out;
  if (wl::lowercaseExtension(out) != wl::kProjectExtension)
    throw wl::UsageError("project create: --out must name a " + std::string(wl::kProjectExtension) +
                         " file, not '" + o.out + "'");
  wl::Project p = wl::newProject(o.input, parseSets(o.sets), wl::modeFromName(o.mode));
  const fs::path abs = fs::absolute(out).lexically_normal();
  p.result_dir = o.result.empty() ? abs.parent_path() / (abs.stem().string() + "-result")
                                  : fs::absolute(o.result).lexically_normal();
  if (abs.has_parent_path()) fs::create_directories(abs.parent_path());
  wl::writeProjectFile(abs, p);
  std::printf("wrote %s: %s %s, mode %s, results in %s\n", abs.c_str(), p.input_kind.c_str(),
              p.input.c_str(), wl::modeName(p.mode), p.result_dir.c_str());
  return wl::cli::kOk;
}

std::string vec3Text(const Eigen::Vector3d& v) {
  char b[120];
  std::snprintf(b, sizeof b, "[%g, %g, %g]", v.x(), v.y(), v.z());
  return b;
}

void showText(const fs::path& file, const wl::Project& p) {
  std::error_code ec;
  std::printf("project       %s\n", fs::absolute(file).lexically_normal().c_str());
  std::printf("input         %s (%s%s)\n", p.input.c_str(), p.input_kind.c_str(),
              fs::exists(p.input, ec) ? "" : ", missing");
  std::printf("mode          %s\n", wl::modeName(p.mode));
  std::printf("result        %s (%s)\n", p.result_dir.empty() ? "none" : p.result_dir.c_str(),
              fs::exists(p.result_dir / "report.json", ec) ? "report.json present"
                                                           : "not reconstructed yet");
  const wl::ParameterSet defaults;
  std::vector<std::string> changed;
  for (const auto& s : wl::parameterTable())
    if (p.parameters.value(s.key) != defaults.value(s.key))
      changed.push_back("  " + s.key + " = " + p.parameters.value(s.key).dump() + " (default " +
                        s.default_value.dump() + ")");
  std::printf("parameters    %zu, %zu differ from the defaults\n", wl::parameterTable().size(),
              changed.size());
  for (const auto& c : changed) std::printf("%s\n", c.c_str());
  const wl::ExtrinsicRecord x = wl::currentExtrinsics(p.parameters);
  std::printf("extrinsics    translation %s m, roll pitch yaw %s deg; %zu in the history\n",
              vec3Text(x.translation_m).c_str(), vec3Text(x.rpy_deg).c_str(),
              p.extrinsics_history.size());
  for (const auto& r : p.extrinsics_history)
    std::printf("  %s  %-7s  %s m  %s deg\n", r.time.c_str(), r.how.c_str(),
                vec3Text(r.translation_m).c_str(), vec3Text(r.rpy_deg).c_str());
  std::printf("views         %zu\n", p.views.size());
  for (const auto& v : p.views)
    std::printf("  scan %d, colour by %s (%s), %g px, %s, camera %s\n", v.current_scan + 1,
                v.colouring.c_str(), v.colour_map.c_str(), v.point_size_px,
                v.accumulate ? "scans accumulated" : "one scan",
                v.camera ? "saved" : "framed on open");
  std::printf("measurements  %zu\n", p.measurements.size());
}

int show(const ShowOptions& o) {
  const wl::Project p = wl::readProjectFile(o.file);
  if (o.json)
    std::cout << wl::projectText(p, {});
  else
    showText(o.file, p);
  return wl::cli::kOk;
}

const bool registered = wl::cli::registerCommand(
    {"project", "Create a project file (.wlproj) or show what one holds",
     [](CLI::App& sub) -> wl::cli::Runner {
       sub.require_subcommand(1);
       auto c = std::make_shared<CreateOptions>();
       CLI::App* cr = sub.add_subcommand("create", "A project on a mission or scan folder");
       cr->add_option("input", c->input, "mission directory or folder of scans")->required();
       cr->add_option("--out", c->out, "the project file to write (FILE.wlproj)")->required();
       cr->add_option("--set", c->sets,
                      "KEY=VALUE: a parameter of the table (waterline-cli reconstruct "
                      "--help-params), repeatable");
       cr->add_option("--mode", c->mode, "online | offline | combined")
           ->check(CLI::IsMember({"online", "offline", "combined"}))
           ->capture_default_str();
       cr->add_option("--result", c->result,
                      "the project's result folder (default: FILE-result beside FILE.wlproj)");
       auto s = std::make_shared<ShowOptions>();
       CLI::App* sh = sub.add_subcommand("show", "What a project file holds");
       sh->add_option("file", s->file, "the project file (.wlproj)")->required();
       sh->add_flag("--json", s->json,
                    "print the project as JSON (this build's version, paths absolute)");
       return [c, s, cr, sh] { return cr->parsed() ? create(*c) : show(*s); };
     }});

}  // namespace
