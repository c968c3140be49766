#pragma once
// Packet capture files, our own reader (docs/formats.md "Packet captures"): classic
// pcap (either byte order, microsecond or nanosecond time stamps) and pcapng (section
// header, interface description, enhanced / simple / obsolete packet blocks, each
// interface with its own link type and time resolution, sections of either byte
// order). The file is memory-mapped and read record by record, so a capture of any
// size streams through the page cache and is never copied whole; the in-memory
// constructor reads bytes a caller holds exactly like a file (the fuzzers, the tests).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace wl {
class MappedFile;
}

namespace wl::capture {

// Link types (tcpdump.org "LINK-LAYER HEADER TYPES") the UDP layer understands.
inline constexpr std::uint32_t kLinkEthernet = 1;
inline constexpr std::uint32_t kLinkRaw = 101;  // a bare IPv4/IPv6 packet
inline constexpr std::uint32_t kLinkLinuxSll = 113;
inline constexpr std::uint32_t kLinkLinuxSll2 = 276;

// One captured frame, pointing into the file's bytes (valid while the reader lives).
struct CaptureRecord {
  std::uint64_t index = 0;   // packet index in the file, 0-based, every packet counted
  std::uint64_t offset = 0;  // byte offset of its record (pcap) or block (pcapng)
  std::int64_t time_ns = 0;  // capture time, nanoseconds since 1970
  std::uint32_t link_type = kLinkEthernet;
  std::uint32_t original_length = 0;  // on the wire; more than `size` when snapped
  const char* data = nullptr;
  std::uint32_t size = 0;  // bytes captured
};

enum class CaptureFormat { Pcap, PcapNg };

class PcapReader {
 public:
  // InputError (file, byte 0) when the file cannot be read or is neither format.
  explicit PcapReader(const std::filesystem::path& file);
  explicit PcapReader(std::unique_ptr<MappedFile> bytes);
  PcapReader(PcapReader&&) noexcept;
  PcapReader& operator=(PcapReader&&) noexcept;
  ~PcapReader();

  // The next packet; false at the end of the file. A record or block cut short by the
  // end of the file ends the capture and is counted in truncatedAtEnd() (a capture
  // stopped mid-write); a damaged header inside the file is an InputError naming the
  // file, the byte offset and the packet index.
  bool next(CaptureRecord& out);

  // Goes on reading at the record or block at byte `offset` (a CaptureRecord::offset of
  // this file) as packet `index`: random access into a capture without reading what comes
  // before. Classic pcap jumps there; pcapng walks the block headers up to it (it must
  // know the interfaces declared before it), reading no packet data.
  void seek(std::uint64_t offset, std::uint64_t index);

  CaptureFormat format() const { return format_; }
  bool bigEndian() const { return big_; }             // of the last section read
  bool nanosecond() const;                            // classic pcap: the 0xa1b23c4d magic
  std::uint32_t snapLength() const;                   // classic pcap (pcapng: of interface 0)
  std::uint64_t packets() const { return packets_; }  // read so far
  std::uint64_t truncatedAtEnd() const { return truncated_; }  // 0 or 1
  std::uint64_t timeWentBackwards() const {
    return backwards_;
  }  // packets earlier than the one before
  std::uint64_t skippedBlocks() const { return skipped_blocks_; }  // pcapng blocks without packets
  const std::filesystem::path& path() const;
  std::uint64_t bytesRead() const { return pos_; }
  std::uint64_t fileSize() const;

 private:
  struct Interface {
    std::uint32_t link_type = 0, snap_length = 0;
    std::uint64_t units_per_s = 1000000;  // if_tsresol
    std::int64_t offset_s = 0;            // if_tsoffset
  };
  void readClassicHeader();
  bool nextClassic(CaptureRecord& out);
  bool nextNg(CaptureRecord& out);
  void readSectionHeader(std::uint64_t at);
  void readInterface(std::uint64_t at, std::uint32_t block_length);
  void finish(CaptureRecord& out);

  std::unique_ptr<MappedFile> map_;
  CaptureFormat format_ = CaptureFormat::Pcap;
  bool big_ = false, nano_ = false;
  std::uint32_t snap_ = 0, link_ = 0;
  std::vector<Interface> interfaces_;
  std::uint64_t pos_ = 0, packets_ = 0, truncated_ = 0, backwards_ = 0, skipped_blocks_ = 0;
  std::int64_t last_time_ns_ = 0;
  bool done_ = false;
};

// True when the bytes begin with a classic pcap magic (either order, either
// resolution) or a pcapng section header.
bool looksLikeCapture(const char* data, std::size_t size);
bool looksLikeCaptureFile(const std::filesystem::path& file);

}  // namespace wl::capture
