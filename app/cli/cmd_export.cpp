// waterline-cli export RESULT_DIR --what dense|map|mesh|occupancy|trajectory --out FILE:
//   one output of a reconstruction in the format its extension names, for the tools
//   downstream (docs/cli.md "export"). The export itself is core/export (exportResult),
//   which the GUI's File > Export calls too; this file is its command line.
//   RESULT_DIR may be a project file (.wlproj): its result folder is read.
#include <iostream>
#include <memory>
#include <string>

#include "app/cli/command_registry.hpp"
#include "core/common/version.hpp"
#include "core/export/result_export.hpp"

namespace {

struct Options {
  std::string input, what, out;
};

int run(const Options& o) {
  wl::ExportRequest request;
  request.input = o.input;
  request.what = o.what;
  request.out = o.out;
  request.written_by = std::string("waterline-cli ") + wl::kVersion;
  const wl::ExportSummary s = wl::exportResult(request);
  if (s.skipped_non_finite)
    std::cerr << "export: " << s.skipped_non_finite
              << " points with a non-finite coordinate were left out\n";
  std::cout << "wrote " << request.out.string() << " (" << s.count << " " << s.unit << ") and "
            << s.side_file.filename().string() << "\n";
  return wl::cli::kOk;
}

const bool registered = wl::cli::registerCommand(
    {"export", "Export one output of a result folder in the format of --out's extension",
     [](CLI::App& sub) -> wl::cli::Runner {
       auto o = std::make_shared<Options>();
       sub.add_option(
              "result", o->input,
              "reconstruction output folder, or a project file (.wlproj): its result folder")
           ->required();
       sub.add_option("--what", o->what, "dense, map, mesh, occupancy or trajectory")
           ->required()
           ->check(CLI::IsMember({"dense", "map", "mesh", "occupancy", "trajectory"}));
       sub.add_option("--out", o->out,
                      "output file: .ply .pcd .las (clouds, occupancy), .ply .obj .stl (mesh), "
                      ".bt (occupancy), .tum .csv (trajectory)")
           ->required();
       return [o] { return run(*o); };
     }});

}  // namespace
