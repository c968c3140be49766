#pragma once
// Peak memory of this process, from /proc/self/status (Linux).
namespace wl {

// VmHWM (peak resident set size) in MiB; 0 when unavailable.
double peakRssMb();
// Current VmRSS in MiB; 0 when unavailable.
double currentRssMb();
// Resets the peak to the current RSS (writes "5" to /proc/self/clear_refs, Linux >= 4.0),
// so that the next peakRssMb() is the peak of what follows. False when not permitted.
bool resetPeakRss();

}  // namespace wl
