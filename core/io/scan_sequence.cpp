#include "core/io/scan_sequence.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/read_cloud.hpp"

namespace wl {
namespace {

namespace fs = std::filesystem;

// "scan2" < "scan10": digit runs compare by value, everything else by character.
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i])) != 0;
    const bool db = std::isdigit(static_cast<unsigned char>(b[j])) != 0;
    if (da && db) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      std::size_t is = i, js = j;  // skip leading zeros
      while (is + 1 < ie && a[is] == '0') ++is;
      while (js + 1 < je && b[js] == '0') ++js;
      if (ie - is != je - js) return ie - is < je - js;
      const int c = a.compare(is, ie - is, b, js, je - js);
      if (c != 0) return c < 0;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

// The timestamp a file name carries, if any: the last number of the stem. A number with
// a fraction ("1317396662.123456", "scan_12.30") is seconds; an integer of 10+ digits is
// a Unix time in s, ms, us or ns by magnitude; shorter integers are frame indices (none).
std::optional<double> timeFromName(const fs::path& file) {
  const std::string s = file.stem().string();
  std::size_t end = s.size();
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(s[end - 1]))) --end;
  if (end == 0) return std::nullopt;
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(s[begin - 1]))) --begin;
  std::string frac, whole = s.substr(begin, end - begin);
  if (begin >= 2 && s[begin - 1] == '.' && std::isdigit(static_cast<unsigned char>(s[begin - 2]))) {
    std::size_t wb = begin - 1;
    while (wb > 0 && std::isdigit(static_cast<unsigned char>(s[wb - 1]))) --wb;
    frac = whole;
    whole = s.substr(wb, begin - 1 - wb);
  }
  if (!frac.empty()) return std::stod(whole + "." + frac);
  if (whole.size() < 10) return std::nullopt;
  const long double v = std::stold(whole);
  if (v >= 1e18L) return static_cast<double>(v / 1e9L);
  if (v >= 1e15L) return static_cast<double>(v / 1e6L);
  if (v >= 1e12L) return static_cast<double>(v / 1e3L);
  return static_cast<double>(v);
}

std::vector<double> readSideFile(const fs::path& file, std::size_t expected) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open");
  std::vector<double> t;
  std::string line;
  std::uint64_t line_no = 0, offset = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::uint64_t at = offset;
    offset += line.size() + 1;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ss(line);
    double v = 0;
    if (!(ss >> v) || !std::isfinite(v))
      throw InputError(file,
                       "line " + std::to_string(line_no) + ": expected one finite number (seconds)",
                       at, line_no);
    if (!t.empty() && !(v > t.back()))
      throw InputError(
          file, "line " + std::to_string(line_no) + ": timestamps must be strictly increasing", at,
          line_no);
    t.push_back(v);
  }
  if (t.size() != expected)
    throw InputError(file, "holds " + std::to_string(t.size()) + " timestamps but the folder has " +
                               std::to_string(expected) +
                               " scan files (one line per file, in file order)");
  return t;
}

}  // namespace

ScanSequence ScanSequence::open(const fs::path& input) {
  std::error_code ec;
  ScanSequence seq;
  seq.root_ = fs::absolute(input, ec).lexically_normal();
  if (fs::is_regular_file(input, ec)) {  // one cloud file: a sequence of one scan
    if (cloudFormatOf(input) == CloudFormat::Unknown)
      throw InputError(input, "not a scan file (.pcd, .ply or KITTI .bin) nor a folder");
    seq.files_.push_back(seq.root_);
    seq.times_s_.push_back(timeFromName(input).value_or(0.0));
    seq.time_source_ = timeFromName(input) ? TimeSource::FileName : TimeSource::Rate;
    seq.sensor_ = "unknown";
    return seq;
  }
  if (!fs::is_directory(input, ec))
    throw InputError(input, pathMissing(ec) ? "no such file or folder" : ec.message());
  if (fs::exists(input / "mission.json", ec)) {
    seq.mission_ = readMission(seq.root_);
    for (const auto& s : seq.mission_->scans) {
      seq.files_.push_back(seq.root_ / s.file);
      seq.times_s_.push_back(s.t);
    }
    seq.sensor_ = seq.mission_->lidar_model;
    seq.time_source_ = TimeSource::Mission;
    return seq;
  }
  // A folder of scans: one format per folder (docs/formats.md, "Scan folders").
  std::map<CloudFormat, std::vector<fs::path>> by_format;
  for (const auto& entry : fs::directory_iterator(input, ec)) {
    if (!entry.is_regular_file()) continue;
    const CloudFormat f = cloudFormatOf(entry.path());
    if (f != CloudFormat::Unknown) by_format[f].push_back(entry.path());
  }
  if (ec) throw InputError(input, "cannot list folder: " + ec.message());
  if (by_format.empty())
    throw InputError(input, "no scan files (.pcd, .ply, .bin) and no mission.json in this folder");
  if (by_format.size() > 1) {
    std::string what = "mixed scan formats in one folder:";
    for (const auto& [f, v] : by_format)
      what += std::string(" ") + std::to_string(v.size()) + " " + cloudFormatName(f) + " (e.g. " +
              v.front().filename().string() + ")";
    throw InputError(input, what + "; keep one format per folder");
  }
  auto& files = by_format.begin()->second;
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return naturalLess(a.filename().string(), b.filename().string());
  });
  for (const auto& f : files) seq.files_.push_back(fs::absolute(f).lexically_normal());
  seq.sensor_ = "unknown";

  if (fs::is_regular_file(input / "timestamps.txt", ec)) {
    seq.times_s_ = readSideFile(input / "timestamps.txt", files.size());
    seq.time_source_ = TimeSource::SideFile;
    return seq;
  }
  std::vector<double> from_names;
  for (const auto& f : files) {
    const auto t = timeFromName(f);
    if (!t || (!from_names.empty() && !(*t > from_names.back()))) break;
    from_names.push_back(*t);
  }
  if (from_names.size() == files.size()) {
    seq.times_s_ = std::move(from_names);
    seq.time_source_ = TimeSource::FileName;
    return seq;
  }
  constexpr double kDefaultRateHz = 10.0;  // a spinning LiDAR's usual revolution rate
  for (std::size_t i = 0; i < files.size(); ++i)
    seq.times_s_.push_back(static_cast<double>(i) / kDefaultRateHz);
  seq.time_source_ = TimeSource::Rate;
  return seq;
}

ScanSequence ScanSequence::fromSource(const fs::path& file, std::vector<double> times_s,
                                      std::string sensor, TimeSource time_source,
                                      std::shared_ptr<const ScanSource> source) {
  ScanSequence seq;
  std::error_code ec;
  seq.root_ = fs::absolute(file, ec).lexically_normal();
  seq.files_.assign(times_s.size(), seq.root_);
  seq.times_s_ = std::move(times_s);
  seq.sensor_ = std::move(sensor);
  seq.time_source_ = time_source;
  seq.source_ = std::move(source);
  return seq;
}

double ScanSequence::timestamp(std::size_t i) const { return times_s_.at(i); }

const fs::path& ScanSequence::file(std::size_t i) const { return files_.at(i); }

PointCloud ScanSequence::load(std::size_t i) const {
  ReadStats stats;
  return load(i, stats);
}

PointCloud ScanSequence::load(std::size_t i, ReadStats& stats) const {
  if (i >= files_.size())
    throw UsageError("ScanSequence::load: index " + std::to_string(i) + " out of range (" +
                     std::to_string(files_.size()) + " scans)");
  PointCloud c = source_ ? source_->load(i, stats) : readCloud(files_[i], stats);
  c.timestamp_s = times_s_[i];
  return c;
}

}  // namespace wl
