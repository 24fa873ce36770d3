#include "mcap_writer.hpp"

#include <algorithm>
#include <stdexcept>

#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

namespace stride::viz {
namespace {

constexpr std::uint8_t kMagic[] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Little-endian primitives of the MCAP encoding.
struct Bytes {
  std::vector<std::uint8_t>& out;
  template <class T>
  void le(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i)
      out.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(v) >> (8 * i)));
  }
  void raw(std::span<const std::uint8_t> b) { out.insert(out.end(), b.begin(), b.end()); }
  void str(std::string_view s) {
    le(static_cast<std::uint32_t>(s.size()));
    out.insert(out.end(), s.begin(), s.end());
  }
};

// A record: opcode, uint64 length, then what fill() appends.
template <class Fill>
void record(std::vector<std::uint8_t>& out, std::uint8_t opcode, Fill fill) {
  out.push_back(opcode);
  const std::size_t length_at = out.size();
  out.resize(out.size() + 8);
  const std::size_t start = out.size();
  Bytes b{out};
  fill(b);
  const std::uint64_t length = out.size() - start;
  for (int i = 0; i < 8; ++i) out[length_at + i] = static_cast<std::uint8_t>(length >> (8 * i));
}

std::uint32_t crc32Of(std::uint32_t crc, std::span<const std::uint8_t> bytes) {
  // zlib's crc32 takes a uInt length: feed large spans in pieces.
  while (!bytes.empty()) {
    const std::size_t n = std::min<std::size_t>(bytes.size(), 1u << 30);
    crc = static_cast<std::uint32_t>(::crc32(crc, bytes.data(), static_cast<uInt>(n)));
    bytes = bytes.subspan(n);
  }
  return crc;
}

std::vector<std::uint8_t> compress(McapCompression c, int level, std::span<const std::uint8_t> in) {
  std::vector<std::uint8_t> out;
  if (c == McapCompression::kZstd) {
    out.resize(ZSTD_compressBound(in.size()));
    const std::size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(), level);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
    out.resize(n);
  } else if (c == McapCompression::kLz4) {
    // The lz4 frame format (what MCAP's "lz4" means), one frame per chunk.
    out.resize(LZ4F_compressFrameBound(in.size(), nullptr));
    const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), nullptr);
    if (LZ4F_isError(n)) throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(n));
    out.resize(n);
  } else {
    out.assign(in.begin(), in.end());
  }
  return out;
}

const char* compressionName(McapCompression c) {
  return c == McapCompression::kZstd ? "zstd" : c == McapCompression::kLz4 ? "lz4" : "";
}

}  // namespace

McapWriter::McapWriter(Sink sink, McapOptions options)
    : sink_(std::move(sink)), options_(std::move(options)) {
  std::vector<std::uint8_t> out(std::begin(kMagic), std::end(kMagic));
  record(out, kHeader, [&](Bytes& b) {
    b.str(options_.profile);
    b.str(options_.library);
  });
  emit(out);
}

void McapWriter::emit(std::span<const std::uint8_t> bytes) {
  if (!finished_) data_crc_ = crc32Of(data_crc_, bytes);
  position_ += bytes.size();
  sink_(bytes);
}

std::uint16_t McapWriter::addSchema(std::string_view name, std::string_view encoding,
                                    std::span<const std::uint8_t> data) {
  const std::uint16_t id = ++schemas_;
  const std::size_t at = schema_records_.size();
  record(schema_records_, kSchema, [&](Bytes& b) {
    b.le(id);
    b.str(name);
    b.str(encoding);
    b.le(static_cast<std::uint32_t>(data.size()));
    b.raw(data);
  });
  chunk_.insert(chunk_.end(), schema_records_.begin() + static_cast<std::ptrdiff_t>(at),
                schema_records_.end());
  return id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema_id, std::string_view topic,
                                     std::string_view message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
  const std::uint16_t id = ++channels_;
  const std::size_t at = channel_records_.size();
  record(channel_records_, kChannel, [&](Bytes& b) {
    b.le(id);
    b.le(schema_id);
    b.str(topic);
    b.str(message_encoding);
    std::vector<std::uint8_t> map;
    Bytes m{map};
    for (const auto& [k, v] : metadata) {
      m.str(k);
      m.str(v);
    }
    b.le(static_cast<std::uint32_t>(map.size()));
    b.raw(map);
  });
  chunk_.insert(chunk_.end(), channel_records_.begin() + static_cast<std::ptrdiff_t>(at),
                channel_records_.end());
  channel_counts_[id] = 0;
  return id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint64_t log_time,
                       std::span<const std::uint8_t> data) {
  if (message_count_ == 0) start_time_ = end_time_ = log_time;
  start_time_ = std::min(start_time_, log_time);
  end_time_ = std::max(end_time_, log_time);
  const bool first_in_chunk = chunk_index_.empty();
  if (first_in_chunk) chunk_start_ = chunk_end_ = log_time;
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_index_[channel_id].emplace_back(log_time, chunk_.size());
  record(chunk_, kMessage, [&](Bytes& b) {
    b.le(channel_id);
    b.le(sequence_[channel_id]++);
    b.le(log_time);
    b.le(log_time);  // publish time: the same simulated time
    b.raw(data);
  });
  ++message_count_;
  ++channel_counts_[channel_id];
  if (chunk_.size() >= options_.chunk_size) flushChunk();
}

void McapWriter::flushChunk() {
  if (chunk_.empty()) return;
  const std::vector<std::uint8_t> compressed =
      compress(options_.compression, options_.zstd_level, chunk_);
  ChunkIndex index{};
  index.start_time = chunk_index_.empty() ? 0 : chunk_start_;
  index.end_time = chunk_index_.empty() ? 0 : chunk_end_;
  index.offset = position_;
  index.compressed = compressed.size();
  index.uncompressed = chunk_.size();
  std::vector<std::uint8_t> out;
  record(out, kChunk, [&](Bytes& b) {
    b.le(index.start_time);
    b.le(index.end_time);
    b.le(static_cast<std::uint64_t>(chunk_.size()));
    b.le(crc32Of(0, chunk_));
    b.str(compressionName(options_.compression));
    b.le(static_cast<std::uint64_t>(compressed.size()));
    b.raw(compressed);
  });
  index.length = out.size();
  const std::size_t indexes_at = out.size();
  for (const auto& channel_entries : chunk_index_) {
    // Not a structured binding: clang 14 cannot capture one in the lambda below.
    const auto& channel = channel_entries.first;
    const auto& entries = channel_entries.second;
    index.index_offsets[channel] = position_ + out.size();
    record(out, kMessageIndex, [&](Bytes& b) {
      b.le(channel);
      b.le(static_cast<std::uint32_t>(entries.size() * 16));
      for (const auto& [time, offset] : entries) {
        b.le(time);
        b.le(offset);
      }
    });
  }
  index.index_length = out.size() - indexes_at;
  emit(out);
  chunks_.push_back(std::move(index));
  chunk_.clear();
  chunk_index_.clear();
}

std::uint64_t McapWriter::messageCount(std::uint16_t channel_id) const {
  const auto it = channel_counts_.find(channel_id);
  return it == channel_counts_.end() ? 0 : it->second;
}

void McapWriter::finish() {
  if (finished_) return;
  flushChunk();
  std::vector<std::uint8_t> out;
  record(out, kDataEnd, [&](Bytes& b) { b.le(data_crc_); });
  emit(out);
  finished_ = true;  // the data section's CRC is complete

  const std::uint64_t summary_start = position_;
  std::vector<std::uint8_t> summary;
  struct Group {
    std::uint8_t opcode;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](std::uint8_t opcode, auto fill) {
    const std::size_t at = summary.size();
    fill();
    if (summary.size() > at) groups.push_back({opcode, summary_start + at, summary.size() - at});
  };
  group(kSchema,
        [&] { summary.insert(summary.end(), schema_records_.begin(), schema_records_.end()); });
  group(kChannel,
        [&] { summary.insert(summary.end(), channel_records_.begin(), channel_records_.end()); });
  group(kStatistics, [&] {
    record(summary, kStatistics, [&](Bytes& b) {
      b.le(message_count_);
      b.le(schemas_);
      b.le(static_cast<std::uint32_t>(channels_));
      b.le(std::uint32_t{0});  // attachments
      b.le(std::uint32_t{0});  // metadata
      b.le(static_cast<std::uint32_t>(chunks_.size()));
      b.le(start_time_);
      b.le(end_time_);
      b.le(static_cast<std::uint32_t>(channel_counts_.size() * 10));
      for (const auto& [channel, n] : channel_counts_) {
        b.le(channel);
        b.le(n);
      }
    });
  });
  group(kChunkIndex, [&] {
    for (const ChunkIndex& c : chunks_) {
      record(summary, kChunkIndex, [&](Bytes& b) {
        b.le(c.start_time);
        b.le(c.end_time);
        b.le(c.offset);
        b.le(c.length);
        b.le(static_cast<std::uint32_t>(c.index_offsets.size() * 10));
        for (const auto& [channel, offset] : c.index_offsets) {
          b.le(channel);
          b.le(offset);
        }
        b.le(c.index_length);
        b.str(compressionName(options_.compression));
        b.le(c.compressed);
        b.le(c.uncompressed);
      });
    }
  });
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const Group& g : groups) {
    record(summary, kSummaryOffset, [&](Bytes& b) {
      b.le(g.opcode);
      b.le(g.start);
      b.le(g.length);
    });
  }
  // The Footer: its CRC covers the summary section up to and including the field before it.
  summary.push_back(kFooter);
  Bytes b{summary};
  b.le(std::uint64_t{8 + 8 + 4});
  b.le(summary_start);
  b.le(summary_offset_start);
  b.le(crc32Of(0, summary));
  summary.insert(summary.end(), std::begin(kMagic), std::end(kMagic));
  emit(summary);
}

}  // namespace stride::viz
