// waterline-cli mesh CLOUD.ply|.pcd --out MESH.ply [--mesher bpa|poisson] [--bpa-radii-m M ...]
//   [--poisson-depth N] [--export obj,stl]: meshes any cloud with the pipeline's own
//   meshCloud(). The flags are the parameter table's keys (--depth, --radius, ... are the
//   older aliases); the defaults are MeshParams' except three of a generic cloud's: ball
//   pivoting, radii from the point spacing, no density trimming.
#include <tbb/global_control.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "app/cli/command_registry.hpp"
#include "core/common/error.hpp"
#include "core/common/third_party_output.hpp"
#include "core/io/mesh_obj.hpp"
#include "core/io/mesh_stl.hpp"
#include "core/io/ply.hpp"
#include "core/io/read_cloud.hpp"
#include "core/surface/mesher.hpp"

namespace {

struct Options {
  // Unlike the pipeline's input (voxel centres at a known voxel size), any cloud: ball
  // pivoting with radii from its spacing (empty) and no density trimming.
  std::string input, out, mesher = "bpa", viewpoint;
  std::vector<double> radii;
  double trim_quantile = 0.0;
  std::vector<std::string> exports;
  // The rest at MeshParams' defaults (the pipeline's).
  int depth = wl::MeshParams{}.poisson.depth, k = wl::MeshParams{}.normals.k_neighbours;
  int threads = 0;  // ball pivoting's and the normals' workers (0: all cores)
  double point_weight = wl::MeshParams{}.poisson.point_weight;
  double trim_distance = wl::MeshParams{}.poisson.trim_distance_m;
  std::size_t min_component_faces = wl::MeshParams{}.cleanup.min_component_faces;
  bool reestimate = wl::MeshParams{}.reestimate_normals;
};

// >= 0, infinity included (CLI::NonNegativeNumber stops at the largest double).
CLI::Validator nonNegativeOrInf() {
  return CLI::Validator(
      [](std::string& text) {
        char* end = nullptr;
        const double d = std::strtod(text.c_str(), &end);
        const bool ok = !text.empty() && end && *end == '\0' && d >= 0;
        return ok ? std::string() : "must be >= 0 (0 = automatic, inf = off), got " + text;
      },
      "NONNEGATIVE");
}

int run(const Options& o) {
  wl::MeshParams p;
  p.mesher = wl::mesherFromString(o.mesher);
  p.radii_m = o.radii;
  p.poisson.depth = o.depth;
  p.poisson.point_weight = o.point_weight;
  p.poisson.trim_distance_m = o.trim_distance;
  p.poisson.density_trim_quantile = o.trim_quantile;
  p.normals.k_neighbours = o.k;
  p.reestimate_normals = o.reestimate;
  p.cleanup.min_component_faces = o.min_component_faces;
  if (!o.viewpoint.empty()) {
    std::istringstream in(o.viewpoint);
    Eigen::Vector3d v;
    if (!(in >> v.x() >> v.y() >> v.z()))
      throw wl::UsageError("--viewpoint expects \"x y z\" in metres");
    p.viewpoint = v;
  }
  bool obj = false, stl = false;
  for (const auto& e : o.exports) {
    if (e == "obj")
      obj = true;
    else if (e == "stl")
      stl = true;
    else if (e != "ply")
      throw wl::UsageError("--export takes obj, stl (or ply), not '" + e + "'");
  }
  std::optional<tbb::global_control> threads;
  if (o.threads > 0)
    threads.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(o.threads));

  const wl::PointCloud cloud = wl::readCloud(o.input);
  if (cloud.empty()) throw wl::InputError(o.input, "the cloud has no points");
  auto& progress = wl::cli::progress();
  // What the mesher's libraries print goes to MESH.third_party.log (only when they do).
  const std::filesystem::path third_party_log =
      std::filesystem::path(o.out).replace_extension(".third_party.log");
  std::filesystem::remove(third_party_log);
  const wl::ThirdPartyLogScope log_scope(third_party_log);
  const wl::MeshResult r = wl::meshCloud(cloud, p, progress);
  if (r.mesh.empty()) throw wl::Error("the mesher produced no triangles (try a larger --radius)");

  const std::filesystem::path out = o.out;
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  progress.checkCancelled();
  wl::writePlyMesh(out, r.mesh);
  std::vector<std::filesystem::path> written{out};
  if (obj) {
    progress.checkCancelled();
    const std::filesystem::path obj_file = std::filesystem::path(out).replace_extension(".obj");
    const std::filesystem::path mtl_file = wl::writeObjMesh(obj_file, r.mesh);
    written.push_back(obj_file);
    written.push_back(mtl_file);
  }
  if (stl) {
    progress.checkCancelled();
    written.push_back(std::filesystem::path(out).replace_extension(".stl"));
    wl::writeStlMesh(written.back(), r.mesh);
  }
  std::cout << "mesher " << wl::mesherName(p.mesher) << ": " << r.input_points << " points -> "
            << r.mesh.vertexCount() << " vertices, " << r.mesh.faceCount() << " faces in "
            << r.wall_s << " s";
  if (!r.radii_m.empty()) {
    std::cout << " (radii";
    for (double x : r.radii_m) std::cout << ' ' << x;
    std::cout << " m)";
  }
  std::cout << (r.normals_estimated ? ", normals estimated" : "") << "\n";
  for (const auto& f : written) std::cout << "wrote " << f.string() << "\n";
  std::cout.flush();
  wl::cli::reportThirdPartyLog(third_party_log);
  return wl::cli::kOk;
}

const bool registered = wl::cli::registerCommand(
    {"mesh", "Mesh any cloud (ball pivoting or screened Poisson), the pipeline's own code",
     [](CLI::App& sub) -> wl::cli::Runner {
       auto o = std::make_shared<Options>();
       sub.add_option("cloud", o->input, "input cloud (.ply, .pcd or KITTI .bin)")->required();
       sub.add_option("--out", o->out, "output mesh (binary PLY)")->required();
       sub.add_option("--mesher", o->mesher, "bpa (ball pivoting) or poisson")
           ->check(CLI::IsMember({"bpa", "poisson"}));
       // Flags named after the parameter table's keys; the older names are aliases.
       sub.add_option(
              "--bpa-radii-m,--radius", o->radii,
              "ball radii in metres (several allowed; default: 1, 2, 4 x twice the point spacing; "
              "alias --radius)")
           ->check(CLI::PositiveNumber);
       sub.add_option("--poisson-depth,--depth", o->depth, "Poisson octree depth (alias --depth)")
           ->check(CLI::Range(1, 16))
           ->capture_default_str();
       sub.add_option("--poisson-point-weight,--point-weight", o->point_weight,
                      "Poisson screening weight (alias --point-weight)")
           ->check(CLI::NonNegativeNumber)
           ->capture_default_str();
       sub.add_option(
              "--poisson-trim-distance-m,--trim-distance", o->trim_distance,
              "Poisson: drop vertices farther than this from the points (m; 0 = automatic: 2 leaf "
              "cells, the default; inf = no distance trimming; alias --trim-distance)")
           ->check(nonNegativeOrInf());
       sub.add_option("--poisson-trim-quantile,--trim-quantile", o->trim_quantile,
                      "Poisson: drop this share of lowest-density vertices (default 0; alias "
                      "--trim-quantile)")
           ->check(CLI::Range(0.0, 1.0));
       sub.add_option("--export", o->exports, "also write obj and/or stl next to --out")
           ->delimiter(',');
       sub.add_option("--viewpoint", o->viewpoint, "orient estimated normals toward \"x y z\"");
       sub.add_option("--normal-neighbours,--k", o->k,
                      "neighbours for normal estimation (alias --k)")
           ->check(CLI::Range(3, 200))
           ->capture_default_str();
       sub.add_flag("--reestimate-normals", o->reestimate, "ignore the cloud's normals");
       sub.add_option("--min-component-faces", o->min_component_faces,
                      "drop smaller connected components");
       sub.add_option("--threads", o->threads, "worker threads (default: all cores)")
           ->check(CLI::NonNegativeNumber);
       return [o] { return run(*o); };
     }});

}  // namespace
