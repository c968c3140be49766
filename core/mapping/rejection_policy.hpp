#pragma once
// Step 5 of each registration: whether its result is kept, and whether it is doubtful.
// A rejected registration changes nothing; a doubtful one is kept only when the gap to
// the last registered pose cannot be shortened (registerSequence then registers a scan
// in between and tries again, docs/registration.md "Tracking").
#include <cstddef>
#include <functional>
#include <vector>

#include "core/mapping/fine_alignment.hpp"
#include "core/mapping/motion_prediction.hpp"
#include "core/mapping/registration_params.hpp"
#include "core/mapping/scan_record.hpp"
#include "core/registration/attitude_search.hpp"

namespace wl {

struct Verdict {
  ScanStatus status = ScanStatus::Used;
  bool doubtful = false;
  bool beyond_bound = false;  // moved beyond the motion bound (kept: on a clearly better fit)
};

class RejectionPolicy {
 public:
  explicit RejectionPolicy(RejectionParams p) : p_(p) {}

  // correction: prediction^-1 * result. For a result beyond the motion bound,
  // best_in_bound_overlap is called: the best overlap reached within the bound (the fine
  // stage from the prediction if it stays within, else the fit at the prediction itself).
  Verdict judge(const FineResult& fine, const Pose& correction, const MotionPrediction& prediction,
                const AttitudeSearchResult* attitude,
                const std::function<double()>& best_in_bound_overlap);
  // A registration was kept: a confident one's residual and overlap join the recent window
  // (a doubtful one does not, so a run of poor fits cannot lower the standard). When the
  // view has changed for good, the window restarts from this registration: a doubtful
  // scan that enters the map anyway (enters_map), or the first kept one after the
  // high_residual limit. The map now holds the new view, and the level measured while it
  // did not (or, after the bootstrap, while every scan met a map of its own view) no
  // longer applies.
  void accepted(const IcpResult& r, bool doubtful, bool enters_map);
  // Median residual and overlap of the recent kept registrations (0 before any).
  double recentResidualM() const;
  double recentOverlap() const;
  // Median number of scan points within the overlap distance of the map (0 before any).
  double recentOverlapPoints() const;

 private:
  RejectionParams p_;
  std::vector<double> residuals_m_, overlaps_, overlap_points_;
  int residual_rejections_ = 0;  // consecutive high_residual rejections
};

}  // namespace wl
