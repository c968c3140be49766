// waterline-cli export RESULT_DIR --what dense|map|mesh|occupancy|trajectory --out FILE:
//   one output of a reconstruction in the format its extension names, for the tools
//   downstream (docs/cli.md "export"): clouds as .ply .pcd .las, the mesh as .ply .obj
//   .stl, the occupancy grid as .bt (OctoMap) or its occupied voxel centres as .ply .pcd
//   .las, the trajectory as .tum .csv. Coordinates stay in the result's map frame; every
//   export writes FILE.frame.json beside it saying which frame that is (LAS files also
//   carry it in their WKT record). Written atomically: a failed export leaves no file.
//   RESULT_DIR may be a project file (.wlproj): its result folder is read.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "app/cli/command_registry.hpp"
#include "core/common/error.hpp"
#include "core/common/version.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/json_file.hpp"
#include "core/io/las.hpp"
#include "core/io/mesh_obj.hpp"
#include "core/io/mesh_stl.hpp"
#include "core/io/pcd.hpp"
#include "core/io/ply.hpp"
#include "core/io/read_cloud.hpp"
#include "core/io/tum.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "core/project/project_file.hpp"

namespace fs = std::filesystem;

namespace {

struct Options {
  std::string input, what, out;
};

// The map frame as contract.md defines it (trajectory.tum: the sensor frame of the first
// used scan).
constexpr const char* kFrame =
    "Waterline map frame: the LiDAR sensor frame of the first scan the registration used "
    "(trajectory.tum's first pose is the identity), metres, right-handed; not georeferenced";

const std::map<std::string, std::set<std::string>> kFormats = {
    {"dense", {".ply", ".pcd", ".las"}},
    {"map", {".ply", ".pcd", ".las"}},
    {"mesh", {".ply", ".obj", ".stl"}},
    {"occupancy", {".bt", ".ply", ".pcd", ".las"}},
    {"trajectory", {".tum", ".csv"}}};

fs::path need(const fs::path& dir, const char* name, const std::string& what) {
  const fs::path f = dir / name;
  if (!fs::is_regular_file(f))
    throw wl::InputError(f, "missing: the result folder holds no " + what +
                                " (run reconstruct with a mode that writes it)");
  return f;
}

void copyAtomically(const fs::path& from, const fs::path& to) {
  wl::AtomicFile out(to);
  std::ifstream in(from, std::ios::binary);
  if (!in) throw wl::InputError(from, "cannot be opened");
  out.stream() << in.rdbuf();
  out.commit();
}

void writeCloud(const fs::path& out, const std::string& ext, const wl::PointCloud& c,
                const wl::PlyCloudExtras& extras, nlohmann::json& side) {
  if (ext == ".ply") {
    wl::writePlyCloud(out, c, extras);
  } else if (ext == ".pcd") {
    wl::writePcd(out, c);
  } else {
    const wl::LasWriteStats st = wl::writeLas(out, c);
    side["las"] = {{"scale_m", st.scale_m},
                   {"offset_m", {st.offset[0], st.offset[1], st.offset[2]}},
                   {"user_data", "point source: 0 LiDAR, 1 sonar (occupancy: 2 both)"},
                   {"skipped_non_finite", st.skipped_non_finite}};
    if (st.skipped_non_finite)
      std::cerr << "export: " << st.skipped_non_finite
                << " points with a non-finite coordinate were left out\n";
  }
}

// The result folder RESULT names: itself, or a project file's result folder.
fs::path resultFolder(const fs::path& input, nlohmann::json& side) {
  std::optional<wl::Project> project;
  fs::path dir = wl::resultFolderOf(input, &project);
  if (project) side["project"] = fs::absolute(input).lexically_normal().string();
  return dir;
}

int run(const Options& o) {
  nlohmann::json from_project = nlohmann::json::object();
  const fs::path dir = resultFolder(o.input, from_project);
  if (!fs::is_directory(dir))
    throw wl::InputError(dir, "not a directory (expected a reconstruction's result folder)");
  const fs::path out = o.out;
  const std::string ext = wl::lowercaseExtension(out);
  const auto& allowed = kFormats.at(o.what);
  if (!allowed.count(ext)) {
    std::string list;
    for (const auto& e : allowed) list += (list.empty() ? "" : " ") + e;
    throw wl::UsageError("--what " + o.what + " exports as " + list + ", not '" +
                         (ext.empty() ? out.filename().string() : ext) + "'");
  }
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  nlohmann::json side = {{"file", out.filename().string()},
                         {"what", o.what},
                         {"frame", kFrame},
                         {"units", "m"},
                         {"result_dir", fs::absolute(dir).lexically_normal().string()},
                         {"written_by", std::string("waterline-cli ") + wl::kVersion}};
  side.update(from_project);
  std::uint64_t count = 0;
  std::string unit = "points";
  if (o.what == "dense" || o.what == "map") {
    const fs::path in = need(dir, o.what == "dense" ? "dense.ply" : "map.ply",
                             o.what == "dense" ? "dense cloud (dense.ply)" : "map (map.ply)");
    const wl::PointCloud c = wl::readPlyCloud(in);
    count = c.size();
    writeCloud(out, ext, c, {}, side);
  } else if (o.what == "mesh") {
    const wl::TriangleMesh m = wl::readPlyMesh(need(dir, "mesh.ply", "mesh (mesh.ply)"));
    count = m.faceCount();
    unit = "faces";
    if (ext == ".ply")
      wl::writePlyMesh(out, m);
    else if (ext == ".obj")
      side["materials"] = wl::writeObjMesh(out, m).filename().string();
    else
      wl::writeStlMesh(out, m);
  } else if (o.what == "occupancy") {
    if (ext == ".bt") {
      copyAtomically(need(dir, "occupancy.bt", "occupancy grid (occupancy.bt)"), out);
      unit = "bytes of OctoMap tree";
      count = fs::file_size(out);
    } else {
      const wl::OccupiedVoxels v =
          wl::readOccupancyPly(need(dir, "occupancy.ply", "occupancy grid (occupancy.ply)"));
      count = v.centres.size();
      unit = "occupied voxel centres";
      side["voxel_size_m"] = v.voxel_size_m;
      wl::PointCloud c = v.centres;
      wl::PlyCloudExtras extras;  // .ply: P(occupied) as its own property, as occupancy.ply
      if (ext == ".ply")
        extras.float_props.push_back({"probability", &v.probability});
      else
        c.intensity = v.probability;  // .pcd / .las: P(occupied) as the intensity
      writeCloud(out, ext, c, extras, side);
      side["intensity"] = "P(occupied) (0..1; LAS: x 65535)";
    }
  } else {
    const wl::Trajectory t =
        wl::readTum(need(dir, "trajectory.tum", "trajectory (trajectory.tum)"));
    count = t.size();
    unit = "poses";
    if (ext == ".tum")
      wl::writeTum(out, t);
    else
      wl::writeTrajectoryCsv(out, t);
  }
  side["count"] = count;
  const fs::path side_file = fs::path(out.string() + ".frame.json");
  wl::writeJsonFile(side_file, side);
  std::cout << "wrote " << out.string() << " (" << count << " " << unit << ") and "
            << side_file.filename().string() << "\n";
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
