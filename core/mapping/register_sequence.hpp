#pragma once
// Algorithm 1 over a whole scan sequence: picks one scan every dt_s ("for i = t to |P|
// step t"), registers it (OnlineRegistration) and carries on after rejections. The next
// scan is loaded and sub-sampled on a second thread while ICP runs on the current one.
#include <vector>

#include "core/common/progress.hpp"
#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/mapping/online_registration.hpp"
#include "core/mapping/scan_record.hpp"

namespace wl {

struct SequenceRegistration {
  Trajectory trajectory;                 // map frame = first used scan's sensor frame
  std::vector<std::size_t> used_indices;  // ScanSequence index of each trajectory pose
  std::vector<ScanRecord> scans;          // every scan looked at, in order
  PointCloud map;                         // merged sub-sampled map (map.ply)
  std::size_t scans_available = 0;        // scans in the sequence
  double wall_s = 0;
  std::size_t rejected() const;
};

// Scan selection of Algorithm 1 line 2 on time stamps: a scan is taken when its time
// reaches the next multiple of dt_s after the last taken scan (within 30 % of the scan
// period, so 10 Hz scans with dt = 1 s take every 10th). After a rejection the very next
// scan is tried, so a sky-looking scan costs 0.1 s of data instead of dt.
// Median interval between consecutive time stamps (the scan period), or 0.1 s; scan
// selection on the dt grid tolerates 0.3 of it.
double scanPeriod(const ScanSequence& seq);

SequenceRegistration registerSequence(const ScanSequence& seq, const RegistrationParams& p,
                                      Progress& progress);

}  // namespace wl
