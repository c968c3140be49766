#pragma once
// The detection harness (docs/sonar.md "Detection"): scores a detector's per-beam
// detections against the simulator's echo truth (truth/sonar_echoes.bin).
//
// Matching is per beam: a detection at bin d of beam b matches a true echo of the same
// ping and beam at bin t when |d - t| <= tolerance_bins (truth ranges are converted to
// bins with the ping's geometry, bin r centred at binRange(r)). A detection is on the
// structure, on the sea bed (the nearer of the two when both are within tolerance) or a
// false alarm. A detection on the sea bed is a correct detection of a real echo but not
// of the structure, so precision is given both ways. A true echo is found when any
// detection of its beam matches it; further detections of the same echo are counted as
// duplicates (they are not false alarms). False alarms per cell are measured on the
// background ping the detector was calibrated on (in-sample) and on the beams of the
// pings that hold no true echo at all (out of sample; side lobes and ghosts land there).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/sonar/detection.hpp"
#include "core/sonar/echo_truth.hpp"
#include "core/sonar/ping.hpp"

namespace wl::sonar {

struct ScoreOptions {
  double tolerance_bins = 2;
};

struct DetectionScore {
  std::string detector;
  std::int64_t pings = 0, detections = 0;
  std::int64_t truth_pings = 0;  // pings scored against truth (recall, precision: NaN if 0)
  std::int64_t structure_echoes = 0, structure_found = 0;  // true echoes, and found
  std::int64_t seabed_echoes = 0, seabed_found = 0;
  std::int64_t on_structure = 0, on_seabed = 0, false_alarms = 0, duplicates = 0;
  double structure_error_sum = 0, structure_abs_error_sum = 0;  // bins, detection - truth
  std::int64_t quiet_cells = 0, quiet_detections = 0;           // beams with no true echo
  std::int64_t background_cells = 0, background_detections = 0;
  double calibrate_s = 0;
  std::vector<double> detect_s;  // per ping

  double recallStructure() const;  // structure_found / structure_echoes (NaN if none)
  double recallSeabed() const;
  double precisionEcho() const;       // (on_structure + on_seabed) / detections
  double precisionStructure() const;  // on_structure / (on_structure + false_alarms)
  double seabedShare() const;         // on_seabed / detections
  double structureBiasBins() const;   // mean signed error of structure matches
  double structureMaeBins() const;
  double falseAlarmsPerCellBackground() const;
  double falseAlarmsPerCellQuiet() const;
  double msPerPingMean() const, msPerPingMedian() const, msPerPingP95() const, msPerPingMax() const;
};

// Adds one ping's detections against its truth row (structure_m and seabed_m: one range
// per beam, NaN where none); counts it in truth_pings (not in pings, which the caller
// counts). Throws UsageError when the row is not one per beam.
void scorePing(const Ping& ping, std::span<const Detection> detections,
               std::span<const float> structure_m, std::span<const float> seabed_m,
               const ScoreOptions& o, DetectionScore& s);
// Adds the detections on the (empty) background ping.
void scoreBackground(const Ping& background, std::span<const Detection> detections,
                     DetectionScore& s);

// Calibrates d on background, runs it on every ping (timing each detect()) and scores
// them against truth (pings[i] is truth row i; truth may be null: then only the false
// alarms on the background and the timing are measured).
DetectionScore scoreDetector(Detector& d, const Ping& background, std::span<const Ping> pings,
                             const EchoTruth* truth, const ScoreOptions& o = {});

// Sums b into a (same detector; e.g. the missions of one benchmark).
void accumulate(DetectionScore& a, const DetectionScore& b);

}  // namespace wl::sonar
