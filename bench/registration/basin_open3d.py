#!/usr/bin/python3
"""Open3D's side of bench_basin: point-to-plane ICP and GICP from the starts bench_basin wrote.

    /usr/bin/python3 basin_open3d.py WORK/pairs.json OUT.json

pairs.json (written by bench_basin): per pair the target/source PLY files (next to it), the
correspondence bounds (m, already scaled for the pair), the iteration cap, the pipeline's
Huber scale and every start (4x4, row-major, source -> target). For every pair, start,
bound and method this runs one Open3D registration and records its transform and the wall
time of the whole call: the target's normals (point-to-plane) or both clouds' covariances
(GICP) are estimated inside the timed call, as our methods build their k-d tree, normals
and voxel map inside theirs. Scoring is bench_basin's (same code for every method).

Normals and covariances: hybrid search, radius NORMAL_RADIUS_M (x the pair's length
scale: 2 map voxels of 0.5 m) and at most NORMAL_MAX_NN neighbours (Open3D's usual
radius = 2 voxels, max_nn = 30). Convergence: Open3D's ICPConvergenceCriteria with
relative fitness and RMSE 1e-6 (its defaults) and max_iteration = the pair's cap.
"""
import json
import os
import sys
import time

import numpy as np
import open3d as o3d

NORMAL_RADIUS_M = 1.0  # LiDAR units; x length_scale
NORMAL_MAX_NN = 30
GICP_EPSILON = 1e-3  # Open3D's default covariance regularisation (scale-free)

reg = o3d.pipelines.registration


def search_param(pair):
    return o3d.geometry.KDTreeSearchParamHybrid(
        radius=NORMAL_RADIUS_M * pair["length_scale"], max_nn=NORMAL_MAX_NN)


def criteria(pair):
    return reg.ICPConvergenceCriteria(relative_fitness=1e-6, relative_rmse=1e-6,
                                      max_iteration=int(pair["max_iterations"]))


def p2plane(kernel):
    def run(pair, source, target, init, bound_m):
        tgt = o3d.geometry.PointCloud(target)
        tgt.estimate_normals(search_param(pair))
        est = (reg.TransformationEstimationPointToPlane(reg.HuberLoss(k=pair["huber_m"]))
               if kernel else reg.TransformationEstimationPointToPlane())
        return reg.registration_icp(source, tgt, bound_m, init, est, criteria(pair))
    return run


def gicp(pair, source, target, init, bound_m):
    src = o3d.geometry.PointCloud(source)
    tgt = o3d.geometry.PointCloud(target)
    src.estimate_covariances(search_param(pair))
    tgt.estimate_covariances(search_param(pair))
    est = reg.TransformationEstimationForGeneralizedICP(epsilon=GICP_EPSILON)
    return reg.registration_generalized_icp(src, tgt, bound_m, init, est, criteria(pair))


# name, description, function (pair, source, target, init 4x4, bound) -> RegistrationResult
METHODS = [
    ("o3d_p2plane", "Open3D point-to-plane ICP, no kernel", p2plane(False)),
    ("o3d_p2plane_huber", "Open3D point-to-plane ICP, Huber (pipeline scale)", p2plane(True)),
    ("o3d_gicp", "Open3D generalized ICP, epsilon 1e-3, no kernel", gicp),
]


def read_cloud(path):
    cloud = o3d.io.read_point_cloud(path)
    if not cloud.has_points():
        sys.exit(f"basin_open3d.py: {path}: no points read")
    return cloud


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: basin_open3d.py WORK/pairs.json OUT.json")
    pairs_file, out_file = sys.argv[1], sys.argv[2]
    try:
        with open(pairs_file) as f:
            pairs = json.load(f)["pairs"]
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"basin_open3d.py: {pairs_file}: {e}")
    work = os.path.dirname(os.path.abspath(pairs_file))
    results = []
    t_all = time.perf_counter()
    for pi, pair in enumerate(pairs):
        target = read_cloud(os.path.join(work, pair["target"]))
        source = read_cloud(os.path.join(work, pair["source"]))
        for bi, bound_m in enumerate(pair["bounds_m"]):
            for name, desc, fn in METHODS:
                t_method = time.perf_counter()
                for s in pair["starts"]:
                    init = np.array(s["initial"], dtype=np.float64).reshape(4, 4)
                    t0 = time.perf_counter()
                    r = fn(pair, source, target, init, bound_m)
                    ms = (time.perf_counter() - t0) * 1e3
                    results.append({"pair": pi, "start": s["id"], "method": name,
                                    "description": desc, "bound_index": bi,
                                    "transform": np.asarray(r.transformation).reshape(-1).tolist(),
                                    "fitness": r.fitness, "inlier_rmse": r.inlier_rmse,
                                    "wall_ms": ms})
                print(f"  open3d {pair['name']} {name} bound {bound_m:g} m: "
                      f"{time.perf_counter() - t_method:.1f} s", flush=True)
    settings = {"open3d_version": o3d.__version__,
                "normals": f"KDTreeSearchParamHybrid(radius={NORMAL_RADIUS_M} m x length scale, "
                           f"max_nn={NORMAL_MAX_NN}), target only (point-to-plane); GICP: "
                           "estimate_covariances with the same search on both clouds",
                "criteria": "ICPConvergenceCriteria(relative_fitness=1e-6, relative_rmse=1e-6, "
                            "max_iteration=cap)",
                "gicp_epsilon": GICP_EPSILON,
                "methods": {name: desc for name, desc, _ in METHODS},
                "total_s": time.perf_counter() - t_all}
    tmp = out_file + ".tmp"
    with open(tmp, "w") as f:
        json.dump({"settings": settings, "results": results}, f)
    os.replace(tmp, out_file)


if __name__ == "__main__":
    main()
