#pragma once
// Algorithm 1 over a whole scan sequence, with tracking that keeps the track
// (docs/registration.md "Tracking and recovery"):
//  - map scans: one every dt_s ("for i = t to |P| step t", on time stamps), merged into
//    the map; after a rejection the very next scan is tried;
//  - tracking scans: when the motion since the last registered pose outruns what one
//    registration can bridge (a predicted rotation beyond the attitude search's budget,
//    or a failed or doubtful registration over a long gap), scans in between are
//    registered for their pose only (bisecting the gap, down to the sensor's rate); they
//    carry a pose in the trajectory but do not enter the map, so Algorithm 1's map stays
//    sampled every dt whatever the sea;
//  - recovery: after consecutive failures at the sensor's rate, global relocalisation
//    against the map (FPFH + sample consensus, core/registration/global_alignment.hpp);
//    when that fails for segment_after_s, a new segment (its own map frame) that is joined
//    to the map once the structure is recognised again.
// Scans are loaded and sub-sampled on a second thread while ICP runs on the current one.
#include <vector>

#include "core/common/progress.hpp"
#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/mapping/online_registration.hpp"
#include "core/mapping/scan_record.hpp"
#include "core/mapping/track_summary.hpp"

namespace wl {

struct SequenceRegistration {
  Trajectory trajectory;                  // every registered scan (map and tracking), map frame
  std::vector<std::size_t> used_indices;  // ScanSequence index of each trajectory pose
  std::vector<ScanRecord> scans;          // one record per scan looked at, by index
  PointCloud map;                         // merged sub-sampled map (map.ply)
  std::size_t scans_available = 0;        // scans in the sequence
  double wall_s = 0;
  RecoveryCounts recovery;       // relocalisations, segments
  std::size_t rejected() const;  // scans looked at without a pose
};

// Median interval between consecutive time stamps (the scan period), or 0.1 s; scan
// selection on the dt grid tolerates 0.3 of it.
double scanPeriod(const ScanSequence& seq);

SequenceRegistration registerSequence(const ScanSequence& seq, const RegistrationParams& p,
                                      Progress& progress);

}  // namespace wl
