#include "core/capture/capture_reader.hpp"

#include <algorithm>
#include <sstream>

#include "core/capture/bytes.hpp"
#include "core/capture/ouster.hpp"
#include "core/common/error.hpp"
#include "core/io/mapped_file.hpp"

namespace wl::capture {
namespace {

// Data packets kept back to decide the model before decoding starts (about 0.1 s of a
// VLP-16, 35 ms of an HDL-32E).
constexpr std::size_t kProbePackets = 64;

bool looksLikeVelodyneData(const UdpDatagram& d) {
  if (d.size != kVelodyneDataBytes) return false;
  const std::uint16_t id = le16(d.data);
  return id == 0xEEFF || id == 0xDDFF;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The Ouster metadata beside a capture: a .json whose name (without extension) begins
// the capture's name, e.g. OS-1-128_v2.3.0_1024x10.json for OS-1-128_v2.3.0_1024x10_lb_n3.pcap.
std::filesystem::path metadataBeside(const std::filesystem::path& capture) {
  std::error_code ec;
  std::filesystem::path best;
  const std::string stem = capture.stem().string();
  for (const auto& e : std::filesystem::directory_iterator(
           capture.parent_path().empty() ? std::filesystem::path(".") : capture.parent_path(),
           ec)) {
    if (e.path().extension() != ".json") continue;
    const std::string s = e.path().stem().string();
    if (stem.rfind(s, 0) == 0 && s.size() > best.stem().string().size()) best = e.path();
  }
  return best;
}

}  // namespace

CaptureReader::CaptureReader(const std::filesystem::path& file, CaptureOptions options)
    : CaptureReader(std::make_unique<MappedFile>(file), std::move(options)) {}

CaptureReader::CaptureReader(std::unique_ptr<MappedFile> bytes, CaptureOptions options)
    : pcap_(std::move(bytes)), opt_(std::move(options)) {
  other_port_counts_.assign(65536, 0);
  if (opt_.resume_offset > 0) pcap_.seek(opt_.resume_offset, opt_.resume_packet);
  start();
}

CaptureReader::CaptureReader(CaptureReader&&) noexcept = default;
CaptureReader::~CaptureReader() = default;

bool CaptureReader::nextDatagram(UdpDatagram& out) {
  CaptureRecord r;
  while (pcap_.next(r)) {
    const double t = static_cast<double>(r.time_ns) * 1e-9;
    if (stats_.capture_packets == 0) stats_.first_s = t;
    stats_.last_s = std::max(stats_.last_s, t);
    ++stats_.capture_packets;
    if (udp_.extract(r, out)) {
      last_record_offset_ = r.offset;
      return true;
    }
  }
  udp_.finish();
  stats_.udp = udp_.counts();
  stats_.truncated_at_end = pcap_.truncatedAtEnd();
  stats_.time_backwards = pcap_.timeWentBackwards();
  return false;
}

bool CaptureReader::isDataPort(std::uint16_t port) const {
  if (!opt_.ports.empty())
    return std::find(opt_.ports.begin(), opt_.ports.end(), port) != opt_.ports.end();
  return vendor_ == Vendor::Velodyne ? port == kVelodyneDataPort : port == kOusterLidarPort;
}

// Reads datagrams until the vendor is known and kProbePackets data packets (or all
// there are) are held, decides the model and builds the decoder.
void CaptureReader::start() {
  const std::string model = lower(opt_.model);
  const bool user_ouster = model == "ouster";
  VelodyneModel user_velodyne = VelodyneModel::Unknown;
  if (!model.empty() && !user_ouster) {
    user_velodyne = velodyneModelFromName(opt_.model);
    if (user_velodyne == VelodyneModel::Unknown)
      throw UsageError("unknown sensor model \"" + opt_.model +
                       "\" (HDL-64E, HDL-32E, VLP-16 or Ouster)");
  }
  bool vendor_known = user_ouster || user_velodyne != VelodyneModel::Unknown;
  if (user_ouster) vendor_ = Vendor::Ouster;
  const std::string ext = lower(opt_.calibration.extension().string());
  if (!vendor_known && !opt_.calibration.empty()) {
    vendor_known = true;
    vendor_ = ext == ".json" ? Vendor::Ouster : Vendor::Velodyne;
  }
  std::unique_ptr<OusterMetadata> meta;
  auto loadOuster = [&] {
    std::filesystem::path m = opt_.calibration;
    if (m.empty() && opt_.metadata_beside) m = metadataBeside(path());
    if (m.empty())
      throw InputError(path(),
                       "an Ouster capture needs its sensor metadata JSON (--calibration FILE.json; "
                       "none found beside the capture)");
    meta = std::make_unique<OusterMetadata>(readOusterMetadata(m));
  };
  if (vendor_known && vendor_ == Vendor::Ouster) loadOuster();
  UdpDatagram d;
  while (pending_.size() < kProbePackets && nextDatagram(d)) {
    if (!vendor_known) {  // the first datagram that is plainly a sensor's names the vendor
      if (looksLikeVelodyneData(d) && (opt_.ports.empty() || isDataPort(d.dst_port))) {
        vendor_ = Vendor::Velodyne;
        vendor_known = true;
      } else if (d.dst_port == kOusterLidarPort ||
                 (!opt_.ports.empty() && isDataPort(d.dst_port))) {
        vendor_ = Vendor::Ouster;
        vendor_known = true;
        loadOuster();
      }
    }
    if (vendor_known && isDataPort(d.dst_port) &&
        (vendor_ == Vendor::Ouster ? d.size == ousterPacketBytes(*meta)
                                   : looksLikeVelodyneData(d))) {
      pending_.emplace_back(d.packet, std::string(d.data, d.size));
      noteDataPacket(d.packet);
      pending_time_ns_.push_back(d.time_ns);
    } else {
      route(d);  // positions, other ports, wrong sizes: counted now
    }
  }
  if (pending_.empty()) {
    const std::uint16_t port = stats_.most_common_other_port;
    std::ostringstream os;
    os << "no LiDAR data packets (Velodyne: 1206 bytes to UDP port 2368; Ouster: port 7502";
    if (!opt_.ports.empty()) os << "; or to the ports given";
    os << ") in " << stats_.capture_packets << " packets, " << stats_.udp.datagrams
       << " UDP datagrams";
    if (other_port_counts_[port] > 0)
      os << " (most to port " << port << ": " << other_port_counts_[port] << "; --port)";
    throw InputError(path(), os.str());
  }
  if (vendor_ == Vendor::Ouster) {
    model_ = meta->product.empty() ? "Ouster" : meta->product;
    return_mode_ = "strongest";
    lasers_ = meta->pixels_per_column;
    model_name_ = "Ouster " + meta->product + " (" + meta->profile + ", " +
                  std::to_string(meta->columns_per_frame) + " x " +
                  std::to_string(meta->pixels_per_column) + ")";
    how_ = "UDP port " + std::to_string(kOusterLidarPort) + " packets of " +
           std::to_string(ousterPacketBytes(*meta)) + " bytes, as the metadata " + meta->source +
           " describes";
    nominal_rate_hz_ = meta->rotation_hz * meta->columns_per_frame / meta->columns_per_packet;
    ouster_ = std::make_unique<OusterDecoder>(*meta);
  } else {
    std::vector<std::string> probe;
    for (const auto& p : pending_) probe.push_back(p.second);
    const VelodyneDetection det = detectVelodyne(probe, user_velodyne);
    VelodyneModel m = det.model;
    VelodyneCalibration cal;
    if (!opt_.calibration.empty()) {
      cal = readVelodyneDbXml(opt_.calibration);
      if (m == VelodyneModel::Unknown) m = cal.model;
      if (static_cast<int>(cal.lasers.size()) != velodyneLasers(m))
        throw InputError(opt_.calibration, "a calibration of " + std::to_string(cal.lasers.size()) +
                                               " lasers for a capture of a " +
                                               velodyneModelName(m) + " (" + det.how + ")");
      cal.model = m;
    } else {
      if (m == VelodyneModel::Unknown)
        throw InputError(path(), "cannot tell which Velodyne this is (" + det.how +
                                     "): give --model HDL-64E|HDL-32E|VLP-16");
      if (m == VelodyneModel::Hdl64)
        throw InputError(path(),
                         "an HDL-64E capture (" + det.how +
                             ") needs the sensor's db.xml calibration (--calibration db.xml)");
      cal = fixedVelodyneCalibration(m);
    }
    model_ = velodyneModelName(m);
    return_mode_ = returnModeName(det.returns);
    lasers_ = velodyneLasers(m);
    model_name_ = std::string("Velodyne ") + velodyneModelName(m) + " (" +
                  returnModeName(det.returns) + " return)";
    how_ = det.how;
    nominal_rate_hz_ = 1e6 / velodynePacketPeriodUs(m, det.returns);
    velodyne_.emplace(std::move(cal), det.returns);
  }
  for (std::size_t k = 0; k < pending_.size(); ++k) {
    const auto& [packet, bytes] = pending_[k];
    ++stats_.data_packets;
    const double t = static_cast<double>(pending_time_ns_[k]) * 1e-9;
    if (velodyne_)
      velodyne_->add(bytes.data(), packet, t, done_);
    else
      ouster_->add(bytes.data(), bytes.size(), packet, t, done_);
  }
  pending_.clear();
  pending_time_ns_.clear();
  for (auto& f : done_) ready_.push_back(std::move(f));
  done_.clear();
}

void CaptureReader::route(const UdpDatagram& d) {
  if (vendor_ == Vendor::Velodyne && d.dst_port == kVelodynePositionPort) {
    PositionRecord p;
    if (parseVelodynePosition(d.data, d.size, p)) {
      p.packet = d.packet;
      p.time_s = static_cast<double>(d.time_ns) * 1e-9;
      positions_.push_back(std::move(p));
      ++stats_.position_packets;
      return;
    }
  }
  if (vendor_ == Vendor::Ouster && d.dst_port == kOusterImuPort) {
    ++stats_.position_packets;
    return;
  }
  if (isDataPort(d.dst_port)) {
    ++stats_.wrong_size;
    return;
  }
  ++stats_.other_ports;
  if (++other_port_counts_[d.dst_port] > other_port_counts_[stats_.most_common_other_port])
    stats_.most_common_other_port = d.dst_port;
}

void CaptureReader::pump() {
  UdpDatagram d;
  while (ready_.empty()) {
    if (!nextDatagram(d)) {
      if (velodyne_) velodyne_->finish(done_);
      if (ouster_) ouster_->finish(done_);
      finished_ = true;
      break;
    }
    const bool data =
        isDataPort(d.dst_port) && (velodyne_ ? looksLikeVelodyneData(d) : ouster_->accepts(d.size));
    if (!data) {
      route(d);
      continue;
    }
    ++stats_.data_packets;
    noteDataPacket(d.packet);
    const double t = static_cast<double>(d.time_ns) * 1e-9;
    if (velodyne_)
      velodyne_->add(d.data, d.packet, t, done_);
    else
      ouster_->add(d.data, d.size, d.packet, t, done_);
    for (auto& f : done_) ready_.push_back(std::move(f));
    done_.clear();
  }
  for (auto& f : done_) ready_.push_back(std::move(f));
  done_.clear();
  if (velodyne_) {
    const VelodyneCounts& c = velodyne_->counts();
    stats_.out_of_order = c.out_of_order;
    stats_.dropped = c.dropped;
    stats_.measurements = c.measurements;
    stats_.returns = c.returns;
  } else if (ouster_) {
    stats_.out_of_order = ouster_->counts().out_of_order;
    stats_.dropped = ouster_->counts().dropped;
    stats_.measurements = ouster_->counts().measurements;
    stats_.returns = ouster_->counts().returns;
  }
}

void CaptureReader::noteDataPacket(std::uint64_t packet) {
  data_offsets_.emplace_back(packet, last_record_offset_);
}

// The frame's resume point: the last data packet before its first one. Frames come out in
// the order of their first packets, so the entries before that one are dropped.
void CaptureReader::setResume(LidarFrame& frame) {
  while (data_offsets_.size() >= 2 && data_offsets_[1].first < frame.first_packet)
    data_offsets_.pop_front();
  const bool before = !data_offsets_.empty() && data_offsets_.front().first < frame.first_packet;
  frame.resume_packet = before ? data_offsets_.front().first : opt_.resume_packet;
  frame.resume_offset = before ? data_offsets_.front().second : opt_.resume_offset;
}

bool CaptureReader::next(LidarFrame& out) {
  if (ready_.empty() && !finished_) pump();
  if (ready_.empty()) return false;
  LidarFrame used = std::move(out);
  out = std::move(ready_.front());
  ready_.pop_front();
  setResume(out);
  if (velodyne_)
    velodyne_->recycle(std::move(used));
  else if (ouster_)
    ouster_->recycle(std::move(used));
  return true;
}

std::string CaptureReader::sensor() const { return model_name_; }

std::string CaptureReader::calibrationSource() const {
  if (velodyne_) return velodyne_->calibration().source;
  if (ouster_) return ouster_->metadata().source;
  return "";
}

}  // namespace wl::capture
