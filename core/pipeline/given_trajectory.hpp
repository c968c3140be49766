#pragma once
// The registration stage without ICP: the scans' poses come from a TUM file (parameter
// trajectory_file, `reconstruct --trajectory FILE.tum`), e.g. a trajectory corrected by
// another tool, or a simulated mission's truth/trajectory.tum to measure what the
// dense / occupancy / mesh stages lose on their own. The scans are selected as
// Algorithm 1 line 2 (one every dt_s, the very next one after a rejection); each is
// matched to the pose with the nearest time stamp, and rejected as no_pose when that is
// farther than kPoseMatchTolerance_s. Scans with fewer than min_points_per_scan returns
// are rejected as too_few_points, as the registration does. The map (map.ply) is built
// from the sub-sampled scans exactly as Algorithm 1's.
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/common/progress.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/mapping/online_registration.hpp"
#include "core/mapping/register_sequence.hpp"

namespace wl {

// TUM time stamps are written with 9 decimals and scan stamps come from the same
// clock: 1 ms tells a pose of this scan from one of its neighbours (>= 10 ms apart at
// any LiDAR rate) while forgiving a writer that rounds to the millisecond.
inline constexpr double kPoseMatchTolerance_s = 1e-3;

// Fingerprint of the file's bytes (FNV-1a 64 of its content, with its size), for the
// stage cache key: editing the file in place re-runs the stage, touching it does not.
// Throws InputError when the file cannot be read.
std::string trajectoryFileFingerprint(const std::filesystem::path& file);

// Poses from `file` (readTum: InputError naming the line of a malformed record) for the
// scans of seq. Throws InputError when the file holds no pose or none matches a
// selected scan's time stamp.
SequenceRegistration registerFromTrajectory(const ScanSequence& seq,
                                            const std::filesystem::path& file,
                                            const RegistrationParams& p, Progress& progress);

}  // namespace wl
