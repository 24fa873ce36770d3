#include "stride/io/delta_frame.hpp"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <span>

#include "stride/io/schema.hpp"

namespace stride::io {

namespace {

constexpr std::size_t kPrefix = sizeof(flatbuffers::uoffset_t);
constexpr std::size_t kIdentifierAt = kPrefix + sizeof(flatbuffers::uoffset_t);
constexpr std::uint64_t kNoReference = std::numeric_limits<std::uint64_t>::max();
// What a cell no reference covers is predicted as: unknown, the quiet NaN map-fuse writes.
constexpr std::uint32_t kUnknownWord = 0x7fc00000u;

std::uint32_t load32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);  // little-endian hosts only, as the framing
  return v;
}
std::uint64_t load64(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
void store32(std::uint8_t* p, std::uint32_t v) {
  std::memcpy(p, &v, sizeof v);
}
void store64(std::uint8_t* p, std::uint64_t v) {
  std::memcpy(p, &v, sizeof v);
}

std::uint32_t crcOf(const std::uint8_t* size_prefixed, std::size_t size) {
  return static_cast<std::uint32_t>(
      ::crc32(0L, size_prefixed + kPrefix, static_cast<uInt>(size - kPrefix)));
}

// A float array inside a frame's buffer, writable (the buffer is the coder's own copy).
std::uint8_t* arrayBytes(const flatbuffers::Vector<float>* v) {
  return const_cast<std::uint8_t*>(reinterpret_cast<const std::uint8_t*>(v->Data()));
}

std::string_view sourceOf(const fb::Frame& root) {
  return root.source() == nullptr ? std::string_view{} : root.source()->string_view();
}

// The prediction of layer `name` of `map` from the previous map `ref` (nullptr: none): the
// reference's cell at the same place in W. Both maps' origins sit on the same grid when the map
// moved by whole cells, so the shift is origin difference / resolution rounded (half up); any
// other move only makes the prediction worse, never the coding lossy.
void predictLayer(const DeltaReference* ref, std::string_view name, const fb::ElevationMap& map,
                  std::size_t n, std::vector<std::uint32_t>& pred) {
  pred.assign(n, kUnknownWord);
  if (ref == nullptr || map.origin() == nullptr) return;
  const std::size_t nx = map.nx();
  const std::size_t ny = map.ny();
  if (nx == 0 || n != nx * ny || ref->resolution != map.resolution()) return;
  const auto layer = ref->layers.find(name);
  if (layer == ref->layers.end()) return;
  const double qx = (map.origin()->x() - ref->origin_x) / map.resolution();
  const double qy = (map.origin()->y() - ref->origin_y) / map.resolution();
  if (!(std::fabs(qx) < 1e9 && std::fabs(qy) < 1e9)) return;
  const auto dx = static_cast<std::int64_t>(std::floor(qx + 0.5));
  const auto dy = static_cast<std::int64_t>(std::floor(qy + 0.5));
  const auto rnx = static_cast<std::int64_t>(ref->nx);
  const auto rny = static_cast<std::int64_t>(ref->ny);
  const std::vector<std::uint32_t>& words = layer->second;
  if (words.size() != static_cast<std::size_t>(rnx * rny)) return;
  for (std::size_t iy = 0; iy < ny; ++iy) {
    const std::int64_t ry = static_cast<std::int64_t>(iy) + dy;
    if (ry < 0 || ry >= rny) continue;
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const std::int64_t rx = static_cast<std::int64_t>(ix) + dx;
      if (rx < 0 || rx >= rnx) continue;
      pred[ix + nx * iy] = words[static_cast<std::size_t>(rx + rnx * ry)];
    }
  }
}

// Words (the array's values) -> XOR with the prediction -> byte planes, in place.
void encodeArray(std::uint8_t* at, std::size_t n, const std::vector<std::uint32_t>& pred,
                 std::vector<std::uint32_t>& words) {
  words.resize(n);
  std::memcpy(words.data(), at, n * 4);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t w = words[i] ^ pred[i];
    at[i] = static_cast<std::uint8_t>(w);
    at[n + i] = static_cast<std::uint8_t>(w >> 8);
    at[2 * n + i] = static_cast<std::uint8_t>(w >> 16);
    at[3 * n + i] = static_cast<std::uint8_t>(w >> 24);
  }
}

// Byte planes -> XOR with the prediction -> words, in place; the words also into `words`.
void decodeArray(std::uint8_t* at, std::size_t n, const std::vector<std::uint32_t>& pred,
                 std::vector<std::uint32_t>& words) {
  words.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t w = static_cast<std::uint32_t>(at[i]) |
                            static_cast<std::uint32_t>(at[n + i]) << 8 |
                            static_cast<std::uint32_t>(at[2 * n + i]) << 16 |
                            static_cast<std::uint32_t>(at[3 * n + i]) << 24;
    words[i] = w ^ pred[i];
  }
  std::memcpy(at, words.data(), n * 4);
}

// The previous point's coordinate predicts each coordinate: a running XOR three words apart.
void encodeCloud(std::uint8_t* at, std::size_t n, std::vector<std::uint32_t>& words) {
  std::vector<std::uint32_t> pred(n, 0);
  words.resize(n);
  std::memcpy(words.data(), at, n * 4);
  for (std::size_t i = 3; i < n; ++i) pred[i] = words[i - 3];
  encodeArray(at, n, pred, words);
}

void decodeCloud(std::uint8_t* at, std::size_t n, std::vector<std::uint32_t>& words) {
  words.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t w = static_cast<std::uint32_t>(at[i]) |
                      static_cast<std::uint32_t>(at[n + i]) << 8 |
                      static_cast<std::uint32_t>(at[2 * n + i]) << 16 |
                      static_cast<std::uint32_t>(at[3 * n + i]) << 24;
    if (i >= 3) w ^= words[i - 3];
    words[i] = w;
  }
  std::memcpy(at, words.data(), n * 4);
}

void remember(DeltaReference& ref, const fb::Frame& root, const fb::ElevationMap& map,
              std::uint32_t crc) {
  ref.seq = root.seq();
  ref.crc = crc;
  ref.resolution = map.resolution();
  ref.nx = map.nx();
  ref.ny = map.ny();
  ref.origin_x = map.origin() != nullptr ? map.origin()->x() : 0.0;
  ref.origin_y = map.origin() != nullptr ? map.origin()->y() : 0.0;
  ref.layers.clear();
  if (map.layers() == nullptr) return;
  for (const fb::MapLayer* layer : *map.layers()) {
    if (layer->name() == nullptr) continue;
    std::vector<std::uint32_t> words;
    if (layer->data() != nullptr) {
      words.resize(layer->data()->size());
      std::memcpy(words.data(), layer->data()->Data(), words.size() * 4);
    }
    ref.layers.insert_or_assign(layer->name()->str(), std::move(words));
  }
}

std::string_view layerName(const fb::MapLayer& layer) {
  return layer.name() == nullptr ? std::string_view{} : layer.name()->string_view();
}

}  // namespace

bool isDeltaFrame(const std::uint8_t* size_prefixed) {
  return std::memcmp(size_prefixed + kIdentifierAt, kDeltaFrameIdentifier,
                     flatbuffers::kFileIdentifierLength) == 0;
}

bool DeltaEncoder::applies(const Frame& frame) {
  return (frame.type() == fb::Payload::ElevationMap || frame.type() == fb::Payload::PointCloud) &&
         frame.bytes().size() + kDeltaTrailerSize <= kMaxFrameSizeCeiling;
}

void DeltaEncoder::encode(const Frame& frame, AlignedBytes& out) {
  const std::span<const std::uint8_t> in = frame.bytes();
  out.resize(in.size() + kDeltaTrailerSize);
  std::memcpy(out.data(), in.data(), in.size());
  std::uint8_t* base = out.data();
  // The copy has the checked frame's layout: its root is read in place.
  const fb::Frame& root = *flatbuffers::GetSizePrefixedRoot<fb::Frame>(base);
  const std::uint32_t crc = crcOf(in.data(), in.size());
  std::uint64_t ref_seq = kNoReference;
  std::uint32_t ref_crc = 0;
  if (const fb::ElevationMap* map = root.payload_as_ElevationMap()) {
    const auto found = maps_.find(sourceOf(root));
    const DeltaReference* ref = found == maps_.end() ? nullptr : &found->second;
    if (ref != nullptr) {
      ref_seq = ref->seq;
      ref_crc = ref->crc;
    }
    std::vector<std::uint32_t> pred;
    if (map->layers() != nullptr) {
      for (const fb::MapLayer* layer : *map->layers()) {
        if (layer->data() == nullptr) continue;
        const std::size_t n = layer->data()->size();
        predictLayer(ref, layerName(*layer), *map, n, pred);
        encodeArray(arrayBytes(layer->data()), n, pred, words_);
      }
    }
    // The reference is the original map, which the input frame still holds.
    const fb::Frame& original = frame.root();
    remember(maps_[std::string(sourceOf(original))], original, *original.payload_as_ElevationMap(),
             crc);
  } else if (const fb::PointCloud* cloud = root.payload_as_PointCloud()) {
    if (cloud->points() != nullptr)
      encodeCloud(arrayBytes(cloud->points()), cloud->points()->size(), words_);
  }
  std::memcpy(base + kIdentifierAt, kDeltaFrameIdentifier, flatbuffers::kFileIdentifierLength);
  store32(base, static_cast<std::uint32_t>(out.size() - kPrefix));
  std::uint8_t* trailer = base + in.size();
  store64(trailer, ref_seq);
  store32(trailer + 8, ref_crc);
  store32(trailer + 12, crc);
}

std::string DeltaDecoder::restore(AlignedBytes& bytes) {
  constexpr std::size_t kMinimum =
      kIdentifierAt + flatbuffers::kFileIdentifierLength + kDeltaTrailerSize;
  if (bytes.size() < kMinimum)
    return "delta frame of " + std::to_string(bytes.size()) + " bytes is too small (at least " +
           std::to_string(kMinimum) + ")";
  std::uint8_t* base = bytes.data();
  const std::uint8_t* trailer = base + bytes.size() - kDeltaTrailerSize;
  const std::uint64_t ref_seq = load64(trailer);
  const std::uint32_t ref_crc = load32(trailer + 8);
  const std::uint32_t crc = load32(trailer + 12);
  const std::size_t size = bytes.size() - kDeltaTrailerSize;
  bytes.resize(size);
  store32(base, static_cast<std::uint32_t>(size - kPrefix));
  std::memcpy(base + kIdentifierAt, fb::FrameIdentifier(), flatbuffers::kFileIdentifierLength);
  // The structure first (the arrays are still coded, so the values are not checked yet).
  flatbuffers::Verifier verifier(base, size);
  if (!fb::VerifySizePrefixedFrameBuffer(verifier))
    return "delta frame: FlatBuffers verifier rejected the frame (offsets or sizes out of "
           "bounds, or misaligned)";
  const fb::Frame& root = *flatbuffers::GetSizePrefixedRoot<fb::Frame>(base);
  const std::string_view source = sourceOf(root);
  if (const fb::ElevationMap* map = root.payload_as_ElevationMap()) {
    const DeltaReference* ref = nullptr;
    if (ref_seq != kNoReference) {
      const auto found = maps_.find(source);
      if (found == maps_.end())
        return "delta frame: the map is predicted from the map of tick " + std::to_string(ref_seq) +
               ", but no map from \"" + std::string(source) + "\" came before it in this stream";
      if (found->second.seq != ref_seq || found->second.crc != ref_crc)
        return "delta frame: the map is predicted from the map of tick " + std::to_string(ref_seq) +
               ", but the previous map from \"" + std::string(source) +
               "\" in this stream is of tick " + std::to_string(found->second.seq) +
               (found->second.seq == ref_seq ? " with another CRC-32" : "");
      ref = &found->second;
    }
    std::vector<std::uint32_t> pred;
    if (map->layers() != nullptr) {
      for (const fb::MapLayer* layer : *map->layers()) {
        if (layer->data() == nullptr) continue;
        const std::size_t n = layer->data()->size();
        predictLayer(ref, layerName(*layer), *map, n, pred);
        decodeArray(arrayBytes(layer->data()), n, pred, words_);
      }
    }
    const std::uint32_t got = crcOf(base, size);
    if (got != crc)
      return "delta frame: the restored map's CRC-32 is " + std::to_string(got) +
             ", the record says " + std::to_string(crc) + " (a corrupt record)";
    remember(maps_[std::string(source)], root, *map, crc);
    return {};
  }
  if (const fb::PointCloud* cloud = root.payload_as_PointCloud()) {
    if (ref_seq != kNoReference)
      return "delta frame: a PointCloud refers to the map of tick " + std::to_string(ref_seq);
    if (cloud->points() != nullptr)
      decodeCloud(arrayBytes(cloud->points()), cloud->points()->size(), words_);
    const std::uint32_t got = crcOf(base, size);
    if (got != crc)
      return "delta frame: the restored cloud's CRC-32 is " + std::to_string(got) +
             ", the record says " + std::to_string(crc) + " (a corrupt record)";
    return {};
  }
  return std::string("delta frame of a ") + std::string(payloadName(root.payload_type())) +
         ": only ElevationMap and PointCloud frames are stored as delta frames";
}

}  // namespace stride::io
