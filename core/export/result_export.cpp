#include "core/export/result_export.hpp"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/common/error.hpp"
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

namespace wl {
namespace {

// The map frame as contract.md defines it (trajectory.tum: the sensor frame of the first
// used scan).
constexpr const char* kFrame =
    "Waterline map frame: the LiDAR sensor frame of the first scan the registration used "
    "(trajectory.tum's first pose is the identity), metres, right-handed; not georeferenced";

const std::map<std::string, std::set<std::string>>& formats() {
  static const std::map<std::string, std::set<std::string>> f = {
      {"dense", {".ply", ".pcd", ".las"}},
      {"map", {".ply", ".pcd", ".las"}},
      {"mesh", {".ply", ".obj", ".stl"}},
      {"occupancy", {".bt", ".ply", ".pcd", ".las"}},
      {"trajectory", {".tum", ".csv"}}};
  return f;
}

fs::path need(const fs::path& dir, const std::string& name, const std::string& what) {
  const fs::path f = dir / name;
  if (!fs::is_regular_file(f))
    throw InputError(f, "missing: the result folder holds no " + what +
                            " (run reconstruct with a mode that writes it)");
  return f;
}

void copyAtomically(const fs::path& from, const fs::path& to) {
  AtomicFile out(to);
  std::ifstream in(from, std::ios::binary);
  if (!in) throw InputError(from, "cannot be opened");
  out.stream() << in.rdbuf();
  out.commit();
}

void writeCloud(const fs::path& out, const std::string& ext, const PointCloud& c,
                const PlyCloudExtras& extras, nlohmann::json& side, ExportSummary& summary) {
  if (ext == ".ply") {
    writePlyCloud(out, c, extras);
  } else if (ext == ".pcd") {
    writePcd(out, c);
  } else {
    const LasWriteStats st = writeLas(out, c);
    side["las"] = {{"scale_m", st.scale_m},
                   {"offset_m", {st.offset[0], st.offset[1], st.offset[2]}},
                   {"user_data", "point source: 0 LiDAR, 1 sonar (occupancy: 2 both)"},
                   {"skipped_non_finite", st.skipped_non_finite}};
    summary.skipped_non_finite = st.skipped_non_finite;
  }
}

// Reports a phase and stops here when the export was cancelled.
void phase(Progress& progress, std::uint64_t done, const std::string& message) {
  progress.update(done, 3, message);
  progress.checkCancelled();
}

}  // namespace

const std::vector<std::string>& exportKinds() {
  static const std::vector<std::string> k = {"dense", "map", "mesh", "occupancy", "trajectory"};
  return k;
}

const std::set<std::string>& exportFormats(const std::string& what) { return formats().at(what); }

std::string exportSourceFile(const std::string& what, const std::string& extension) {
  if (what == "dense") return "dense.ply";
  if (what == "map") return "map.ply";
  if (what == "mesh") return "mesh.ply";
  if (what == "occupancy") return extension == ".bt" ? "occupancy.bt" : "occupancy.ply";
  return "trajectory.tum";
}

ExportSummary exportResult(const ExportRequest& r, Progress& progress) {
  std::optional<Project> project;
  const fs::path dir = resultFolderOf(r.input, &project);
  if (!fs::is_directory(dir))
    throw InputError(dir, "not a directory (expected a reconstruction's result folder)");
  const fs::path& out = r.out;
  const std::string ext = lowercaseExtension(out);
  const auto& allowed = exportFormats(r.what);
  if (!allowed.count(ext)) {
    std::string list;
    for (const auto& e : allowed) list += (list.empty() ? "" : " ") + e;
    throw UsageError("--what " + r.what + " exports as " + list + ", not '" +
                     (ext.empty() ? out.filename().string() : ext) + "'");
  }
  nlohmann::json side = {{"file", out.filename().string()},
                         {"what", r.what},
                         {"frame", kFrame},
                         {"units", "m"},
                         {"result_dir", fs::absolute(dir).lexically_normal().string()},
                         {"written_by", r.written_by}};
  if (project) side["project"] = fs::absolute(r.input).lexically_normal().string();
  const fs::path in = dir / exportSourceFile(r.what, ext);
  phase(progress, 0, "reading " + in.filename().string());
  ExportSummary summary;
  summary.unit = "points";
  // Each branch reads its input, then checks for a cancel before the first byte is
  // written: after that the (short) write and the side file always complete together.
  if (r.what == "dense" || r.what == "map") {
    const PointCloud c =
        readPlyCloud(need(dir, in.filename().string(),
                          r.what == "dense" ? "dense cloud (dense.ply)" : "map (map.ply)"));
    summary.count = c.size();
    phase(progress, 1, "writing " + out.filename().string());
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    writeCloud(out, ext, c, {}, side, summary);
  } else if (r.what == "mesh") {
    const TriangleMesh m = readPlyMesh(need(dir, "mesh.ply", "mesh (mesh.ply)"));
    summary.count = m.faceCount();
    summary.unit = "faces";
    phase(progress, 1, "writing " + out.filename().string());
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    if (ext == ".ply")
      writePlyMesh(out, m);
    else if (ext == ".obj")
      side["materials"] = writeObjMesh(out, m).filename().string();
    else
      writeStlMesh(out, m);
  } else if (r.what == "occupancy") {
    if (ext == ".bt") {
      const fs::path bt = need(dir, "occupancy.bt", "occupancy grid (occupancy.bt)");
      phase(progress, 1, "writing " + out.filename().string());
      if (out.has_parent_path()) fs::create_directories(out.parent_path());
      copyAtomically(bt, out);
      summary.unit = "bytes of OctoMap tree";
      summary.count = fs::file_size(out);
    } else {
      const OccupiedVoxels v =
          readOccupancyPly(need(dir, "occupancy.ply", "occupancy grid (occupancy.ply)"));
      summary.count = v.centres.size();
      summary.unit = "occupied voxel centres";
      side["voxel_size_m"] = v.voxel_size_m;
      PointCloud c = v.centres;
      PlyCloudExtras extras;  // .ply: P(occupied) as its own property, as occupancy.ply
      if (ext == ".ply")
        extras.float_props.push_back({"probability", &v.probability});
      else
        c.intensity = v.probability;  // .pcd / .las: P(occupied) as the intensity
      phase(progress, 1, "writing " + out.filename().string());
      if (out.has_parent_path()) fs::create_directories(out.parent_path());
      writeCloud(out, ext, c, extras, side, summary);
      side["intensity"] = "P(occupied) (0..1; LAS: x 65535)";
    }
  } else {
    const Trajectory t = readTum(need(dir, "trajectory.tum", "trajectory (trajectory.tum)"));
    summary.count = t.size();
    summary.unit = "poses";
    phase(progress, 1, "writing " + out.filename().string());
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    if (ext == ".tum")
      writeTum(out, t);
    else
      writeTrajectoryCsv(out, t);
  }
  side["count"] = summary.count;
  summary.side_file = fs::path(out.string() + ".frame.json");
  writeJsonFile(summary.side_file, side);
  return summary;
}

}  // namespace wl
