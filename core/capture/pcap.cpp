#include "core/capture/pcap.hpp"

#include <fstream>
#include <limits>
#include <string>

#include "core/capture/bytes.hpp"
#include "core/common/error.hpp"
#include "core/io/mapped_file.hpp"

namespace wl::capture {
namespace {

constexpr std::uint32_t kMagicMicro = 0xa1b2c3d4;
constexpr std::uint32_t kMagicNano = 0xa1b23c4d;
constexpr std::uint32_t kNgSectionHeader = 0x0A0D0D0A;
constexpr std::uint32_t kNgByteOrder = 0x1A2B3C4D;
constexpr std::uint32_t kNgInterface = 1, kNgObsoletePacket = 2, kNgSimplePacket = 3,
                        kNgEnhancedPacket = 6;
// libpcap's own ceiling on one record (MAXIMUM_SNAPLEN): a larger claim is damage.
constexpr std::uint32_t kMaxRecordBytes = 262144;

std::string packetName(std::uint64_t index) { return "packet " + std::to_string(index); }

}  // namespace

bool looksLikeCapture(const char* data, std::size_t size) {
  if (size < 4) return false;
  const std::uint32_t le = le32(data), be = be32(data);
  return le == kMagicMicro || le == kMagicNano || be == kMagicMicro || be == kMagicNano ||
         le == kNgSectionHeader;
}

bool looksLikeCaptureFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char head[4] = {};
  return in.read(head, 4) && looksLikeCapture(head, 4);
}

PcapReader::PcapReader(const std::filesystem::path& file)
    : PcapReader(std::make_unique<MappedFile>(file)) {}

PcapReader::PcapReader(std::unique_ptr<MappedFile> bytes) : map_(std::move(bytes)) {
  const MappedFile& m = *map_;
  if (m.size() < 4) throw InputError(m.path(), "too short for a pcap or pcapng header", 0);
  if (le32(m.data()) == kNgSectionHeader) {
    format_ = CaptureFormat::PcapNg;
    readSectionHeader(0);
  } else {
    readClassicHeader();
  }
}

PcapReader::PcapReader(PcapReader&&) noexcept = default;
PcapReader& PcapReader::operator=(PcapReader&&) noexcept = default;
PcapReader::~PcapReader() = default;

const std::filesystem::path& PcapReader::path() const { return map_->path(); }
bool PcapReader::nanosecond() const { return nano_; }
std::uint64_t PcapReader::fileSize() const { return map_->size(); }
std::uint32_t PcapReader::snapLength() const {
  if (format_ == CaptureFormat::Pcap) return snap_;
  return interfaces_.empty() ? 0 : interfaces_[0].snap_length;
}

void PcapReader::readClassicHeader() {
  const MappedFile& m = *map_;
  const std::uint32_t le = le32(m.data());
  if (le == kMagicMicro || le == kMagicNano) {
    big_ = false;
  } else if (be32(m.data()) == kMagicMicro || be32(m.data()) == kMagicNano) {
    big_ = true;
  } else {
    throw InputError(m.path(),
                     "not a packet capture: the first 4 bytes are neither a pcap magic "
                     "(a1b2c3d4, a1b23c4d, either byte order) nor a pcapng section header",
                     0);
  }
  if (m.size() < 24) throw InputError(m.path(), "pcap file header cut short (24 bytes)", 0);
  const Endian e{big_};
  nano_ = e.u32(m.data()) == kMagicNano;
  const std::uint16_t major = e.u16(m.data() + 4);
  if (major != 2)
    throw InputError(m.path(), "pcap version " + std::to_string(major) + " (only 2.x exists)", 4);
  snap_ = e.u32(m.data() + 16);
  link_ = e.u32(m.data() + 20) & 0xFFFF;  // the upper bits carry FCS information
  pos_ = 24;
}

bool PcapReader::next(CaptureRecord& out) {
  if (done_) return false;
  const bool got = format_ == CaptureFormat::Pcap ? nextClassic(out) : nextNg(out);
  if (!got) {
    done_ = true;
    return false;
  }
  finish(out);
  return true;
}

void PcapReader::seek(std::uint64_t offset, std::uint64_t index) {
  const MappedFile& m = *map_;
  if (offset > m.size())
    throw InputError(m.path(), "seek to byte " + std::to_string(offset) + " beyond the end",
                     offset);
  if (format_ == CaptureFormat::Pcap) {
    if (offset < 24) throw InputError(m.path(), "seek into the pcap file header", offset);
    pos_ = offset;
  } else {
    if (offset < pos_) {
      interfaces_.clear();
      readSectionHeader(0);
    }
    done_ = false;
    CaptureRecord skipped;
    while (pos_ < offset && next(skipped)) {
    }
    if (pos_ != offset)
      throw InputError(m.path(),
                       "byte " + std::to_string(offset) + " does not begin a pcapng block", offset);
  }
  packets_ = index;
  last_time_ns_ = 0;
  done_ = false;
}

void PcapReader::finish(CaptureRecord& out) {
  out.index = packets_++;
  if (out.index > 0 && out.time_ns < last_time_ns_) ++backwards_;
  last_time_ns_ = out.time_ns;
}

bool PcapReader::nextClassic(CaptureRecord& out) {
  const MappedFile& m = *map_;
  if (pos_ == m.size()) return false;
  const std::uint64_t at = pos_;
  if (m.size() - at < 16) {
    ++truncated_;
    return false;
  }
  const Endian e{big_};
  const char* h = m.data() + at;
  const std::uint32_t caplen = e.u32(h + 8), orig = e.u32(h + 12);
  if (caplen > kMaxRecordBytes && caplen > snap_)
    throw InputError(m.path(),
                     packetName(packets_) + ": record claims " + std::to_string(caplen) +
                         " captured bytes, more than the snap length " + std::to_string(snap_),
                     at + 8, packets_);
  if (caplen > orig)
    throw InputError(m.path(),
                     packetName(packets_) + ": captured length " + std::to_string(caplen) +
                         " exceeds the original length " + std::to_string(orig),
                     at + 8, packets_);
  if (m.size() - at - 16 < caplen) {
    ++truncated_;
    return false;
  }
  const std::uint32_t sec = e.u32(h), frac = e.u32(h + 4);
  if (frac >= (nano_ ? 1000000000u : 1000000u))
    throw InputError(m.path(),
                     packetName(packets_) + ": time stamp fraction " + std::to_string(frac) +
                         (nano_ ? " ns" : " us") + " is not below one second",
                     at + 4, packets_);
  out.offset = at;
  out.time_ns = static_cast<std::int64_t>(sec) * 1000000000 +
                static_cast<std::int64_t>(nano_ ? frac : frac * 1000ull);
  out.link_type = link_;
  out.original_length = orig;
  out.data = h + 16;
  out.size = caplen;
  pos_ = at + 16 + caplen;
  return true;
}

void PcapReader::readSectionHeader(std::uint64_t at) {
  const MappedFile& m = *map_;
  if (m.size() - at < 28) throw InputError(m.path(), "pcapng section header cut short", at);
  const std::uint32_t order = le32(m.data() + at + 8);
  if (order == kNgByteOrder) {
    big_ = false;
  } else if (be32(m.data() + at + 8) == kNgByteOrder) {
    big_ = true;
  } else {
    throw InputError(m.path(), "pcapng section header without the 1a2b3c4d byte-order magic",
                     at + 8);
  }
  const Endian e{big_};
  const std::uint32_t len = e.u32(m.data() + at + 4);
  if (len < 28 || len % 4 != 0 || len > m.size() - at)
    throw InputError(m.path(),
                     "pcapng section header length " + std::to_string(len) +
                         " is not a multiple of 4 from 28 to the end of the file",
                     at + 4);
  if (e.u16(m.data() + at + 12) != 1)
    throw InputError(m.path(), "pcapng major version is not 1", at + 12);
  interfaces_.clear();  // interface ids are per section
  pos_ = at + len;
}

void PcapReader::readInterface(std::uint64_t at, std::uint32_t block_length) {
  const MappedFile& m = *map_;
  const Endian e{big_};
  const char* b = m.data() + at;
  if (block_length < 20)
    throw InputError(m.path(), "pcapng interface description block shorter than 20 bytes", at);
  Interface ifc;
  ifc.link_type = e.u16(b + 8);
  ifc.snap_length = e.u32(b + 12);
  // Options: code u16, length u16, value padded to 4 bytes, until opt_endofopt or the end.
  std::uint64_t o = 16;
  while (o + 4 <= block_length - 4) {
    const std::uint16_t code = e.u16(b + o), len = e.u16(b + o + 2);
    if (code == 0) break;
    if (o + 4 + len > block_length - 4)
      throw InputError(m.path(), "pcapng interface option runs past its block", at + o);
    const char* v = b + o + 4;
    if (code == 9 && len >= 1) {  // if_tsresol: 10^-n, or 2^-n with the top bit set
      const std::uint8_t r = u8(v);
      const unsigned n = r & 0x7F;
      if ((r & 0x80) ? n > 63 : n > 19)
        throw InputError(m.path(), "pcapng if_tsresol " + std::to_string(r) + " out of range",
                         at + o + 4);
      std::uint64_t units = 1;
      for (unsigned i = 0; i < n; ++i) units *= (r & 0x80) ? 2 : 10;
      ifc.units_per_s = units;
    } else if (code == 14 && len >= 8) {  // if_tsoffset, seconds
      ifc.offset_s = static_cast<std::int64_t>(e.u64(v));
      if (ifc.offset_s > 1000000000 || ifc.offset_s < -1000000000)
        throw InputError(m.path(), "pcapng if_tsoffset beyond 30 years", at + o + 4);
    }
    o += 4 + ((len + 3u) & ~3u);
  }
  interfaces_.push_back(ifc);
}

bool PcapReader::nextNg(CaptureRecord& out) {
  const MappedFile& m = *map_;
  for (;;) {
    if (pos_ == m.size()) return false;
    const std::uint64_t at = pos_;
    if (m.size() - at < 12) {
      ++truncated_;
      return false;
    }
    const char* b = m.data() + at;
    if (le32(b) == kNgSectionHeader) {  // the same bytes in either order
      readSectionHeader(at);
      continue;
    }
    const Endian e{big_};
    const std::uint32_t type = e.u32(b), len = e.u32(b + 4);
    if (len < 12 || len % 4 != 0)
      throw InputError(m.path(),
                       "pcapng block length " + std::to_string(len) +
                           " is not a multiple of 4 of at least 12 (" + packetName(packets_) +
                           " would be next)",
                       at + 4, packets_);
    if (len > m.size() - at) {
      ++truncated_;
      return false;
    }
    pos_ = at + len;
    if (type == kNgInterface) {
      readInterface(at, len);
      continue;
    }
    if (type != kNgEnhancedPacket && type != kNgSimplePacket && type != kNgObsoletePacket) {
      ++skipped_blocks_;  // name resolution, statistics, custom blocks
      continue;
    }
    std::uint32_t iface = 0, caplen = 0, orig = 0, header = 0;
    std::uint64_t stamp = 0;
    bool stamped = true;
    if (type == kNgSimplePacket) {
      header = 12;
      if (len < 16)
        throw InputError(m.path(), "pcapng simple packet block too short", at, packets_);
      orig = e.u32(b + 8);
      caplen = std::min<std::uint32_t>(orig, len - 16);
      stamped = false;  // a simple packet carries no time: it keeps the previous packet's
    } else {
      header = 28;  // enhanced and obsolete packet blocks alike
      if (len < 32)
        throw InputError(m.path(), packetName(packets_) + ": pcapng packet block too short", at,
                         packets_);
      iface = type == kNgEnhancedPacket ? e.u32(b + 8) : e.u16(b + 8);
      stamp = (static_cast<std::uint64_t>(e.u32(b + 12)) << 32) | e.u32(b + 16);
      caplen = e.u32(b + 20);
      orig = e.u32(b + 24);
      if (caplen > len - 32)
        throw InputError(m.path(),
                         packetName(packets_) + ": captured length " + std::to_string(caplen) +
                             " runs past its block of " + std::to_string(len) + " bytes",
                         at + 20, packets_);
    }
    if (iface >= interfaces_.size())
      throw InputError(m.path(),
                       packetName(packets_) + ": interface " + std::to_string(iface) +
                           " has no interface description block before it",
                       at + 8, packets_);
    const Interface& ifc = interfaces_[iface];
    if (type == kNgSimplePacket && ifc.snap_length > 0) caplen = std::min(caplen, ifc.snap_length);
    out.offset = at;
    if (stamped) {
      const std::uint64_t sec = stamp / ifc.units_per_s, rem = stamp % ifc.units_per_s;
      if (sec > 9000000000ull)  // past the year 2255: nanoseconds would overflow 64 bits
        throw InputError(m.path(), packetName(packets_) + ": time stamp beyond the year 2255",
                         at + 12, packets_);
      const auto frac_ns = static_cast<std::int64_t>(static_cast<long double>(rem) * 1e9L /
                                                     static_cast<long double>(ifc.units_per_s));
      out.time_ns = (static_cast<std::int64_t>(sec) + ifc.offset_s) * 1000000000 + frac_ns;
    } else {
      out.time_ns = last_time_ns_;
    }
    out.link_type = ifc.link_type;
    out.original_length = orig;
    out.data = b + header;
    out.size = caplen;
    return true;
  }
}

}  // namespace wl::capture
