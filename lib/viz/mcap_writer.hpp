#pragma once
// A writer of MCAP files (the container Foxglove reads, mcap.dev's specification, version 0):
// magic, Header, Schema and Channel records, Messages in Chunks (zstd, lz4 or uncompressed)
// each followed by its Message Index records, Data End with the data section's CRC, and a
// summary section (Schemas, Channels, Statistics, Chunk Indexes, Summary Offsets) with its CRC
// in the Footer. Debian 12 has no C++ MCAP library, and the part of the format a writer needs is
// small, so it is written here; the bytes go to a sink (the tool writes them to a file).
#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace stride::viz {

enum class McapCompression { kNone, kZstd, kLz4 };

struct McapOptions {
  McapCompression compression = McapCompression::kZstd;
  std::size_t chunk_size = std::size_t{4} << 20;  // uncompressed bytes before a chunk is closed
  int zstd_level = 1;  // the frames are mostly float noise: higher levels cost time, not bytes
  std::string profile;  // the Header's profile ("" = none)
  std::string library = "stride";
};

class McapWriter {
 public:
  using Sink = std::function<void(std::span<const std::uint8_t>)>;

  // Writes the magic and the Header.
  McapWriter(Sink sink, McapOptions options = {});
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Ids from 1; the records go into the data section before any message that uses them.
  std::uint16_t addSchema(std::string_view name, std::string_view encoding,
                          std::span<const std::uint8_t> data);
  std::uint16_t addChannel(std::uint16_t schema_id, std::string_view topic,
                           std::string_view message_encoding,
                           const std::map<std::string, std::string>& metadata = {});
  // One message; log_time and publish_time in ns.
  void write(std::uint16_t channel_id, std::uint64_t log_time, std::span<const std::uint8_t> data);
  void write(std::uint16_t channel_id, std::uint64_t log_time, std::string_view data) {
    write(channel_id, log_time, {reinterpret_cast<const std::uint8_t*>(data.data()), data.size()});
  }
  // Closes the last chunk and writes Data End, the summary, the Footer and the closing magic.
  void finish();

  std::uint64_t messageCount() const { return message_count_; }
  std::uint64_t messageCount(std::uint16_t channel_id) const;

 private:
  struct ChunkIndex {
    std::uint64_t start_time, end_time, offset, length, index_length, compressed, uncompressed;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };
  void emit(std::span<const std::uint8_t> bytes);  // to the sink, counted and CRCed
  void flushChunk();

  Sink sink_;
  McapOptions options_;
  std::uint64_t position_ = 0;
  std::uint32_t data_crc_ = 0;  // running CRC-32 of everything emitted until Data End
  std::vector<std::uint8_t> schema_records_, channel_records_;  // for the summary
  std::uint16_t schemas_ = 0, channels_ = 0;
  // The open chunk: its records, time range and per-channel (log_time, offset) index.
  std::vector<std::uint8_t> chunk_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::vector<ChunkIndex> chunks_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::uint64_t message_count_ = 0, start_time_ = 0, end_time_ = 0;
  bool finished_ = false;
};

}  // namespace stride::viz
