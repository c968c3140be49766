# core/occupancy: OctoMap fusion with per-scan sensor origins (seed paper Sec. 4.2,
# Algorithm 2 line 10), probability export, grid union (Algorithm 3 line 13).
# Debian's OctoMap is single-threaded; the ray/key phase and the tree update are
# parallelised here with TBB and give the same tree as OcTree::insertPointCloud.
waterline_core_module(occupancy
  DEPS wl_io wl_geometry
  LIBS octomap octomath TBB::tbb Eigen3::Eigen)
