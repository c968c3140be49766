#pragma once
// One output of a reconstruction's result folder exported in the format its file's
// extension names, for the tools downstream (docs/cli.md "export"): clouds (dense, map) as
// .ply .pcd .las, the mesh as .ply .obj (+ .mtl) .stl, the occupancy grid as .bt (OctoMap)
// or its occupied voxel centres as .ply .pcd .las, the trajectory as .tum .csv.
// Coordinates stay in the result's map frame; every export writes FILE.frame.json beside
// it saying which frame that is (LAS files also carry it in their WKT record). Written
// atomically: a failed or cancelled export leaves no file. `waterline-cli export` and the
// GUI's File > Export both call exportResult, so both write the same bytes.
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "core/common/progress.hpp"

namespace wl {

// The outputs that can be exported: dense, map, mesh, occupancy, trajectory.
const std::vector<std::string>& exportKinds();
// The extensions (".ply", ...) `what` exports as; throws std::out_of_range for an unknown
// kind.
const std::set<std::string>& exportFormats(const std::string& what);
// The file of the result folder an export of `what` reads ("mesh.ply"); for occupancy the
// one its extension needs (".bt": occupancy.bt, else occupancy.ply).
std::string exportSourceFile(const std::string& what, const std::string& extension);

struct ExportRequest {
  std::filesystem::path input;  // a result folder, or a project file (its result folder)
  std::string what;             // one of exportKinds()
  std::filesystem::path out;    // the file; its extension picks the format
  std::string written_by;       // for the side file: "waterline-cli 0.1.0"
};

struct ExportSummary {
  std::uint64_t count = 0;
  std::string unit;  // what count counts: "points", "faces", "poses", ...
  std::filesystem::path side_file;
  std::uint64_t skipped_non_finite = 0;  // LAS: points left out for a non-finite coordinate
};

// Reads the output and writes request.out and its side file. progress: update() between
// the phases (read, write); cancelled before the write, it throws CancelledError and no
// file is written. Throws UsageError for an extension `what` does not export as,
// InputError naming the file for a missing or bad input, Error for a failed write.
ExportSummary exportResult(const ExportRequest& request, Progress& progress = Progress::null());

}  // namespace wl
