// Delta frames (formats/README.md "Delta frames"): a record's ElevationMap and PointCloud frames
// stored as XOR with a prediction, in byte planes, restored byte for byte by every Reader.
// Independent truths: the stored words of a small map and a small cloud computed here from the
// documented rule (not through the coder), zlib's CRC-32 as the trailer says, and the frames
// themselves (a restored frame has the original's bytes). The committed golden stream
// (tests/io/data/delta-frames.strd) pins the format: today's encoder must write exactly it, and
// every future reader must read it back to the same frames.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "sample_frames.hpp"
#include "stream_buffers.hpp"
#include "stride/io/delta_frame.hpp"
#include "stride/io/error.hpp"

namespace stride {
namespace {

using io::Encoding;

constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

std::uint32_t bitsOf(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// A map around (x0, y0) in whole cells, with the known cells a function of their place in W
// (so a map that moved shows the same values at the same places) plus `change` at one cell.
fb::FrameT movingMap(std::uint64_t seq, int cell_x0, int cell_y0, std::uint32_t nx,
                     std::uint32_t ny, float change, const char* source = "map-score",
                     double resolution = 0.04) {
  fb::FrameT f;
  f.version = io::kFormatVersion;
  f.seq = seq;
  f.stamp = 0.0025 * static_cast<double>(seq);
  f.source = source;
  fb::ElevationMapT m;
  m.resolution = resolution;
  m.nx = nx;
  m.ny = ny;
  m.origin = std::make_unique<fb::Vec2>(cell_x0 * resolution, cell_y0 * resolution);
  for (const char* name : {"elevation", "score", "variance"}) {
    auto layer = std::make_unique<fb::MapLayerT>();
    layer->name = name;
    for (std::uint32_t iy = 0; iy < ny; ++iy) {
      for (std::uint32_t ix = 0; ix < nx; ++ix) {
        const int gx = cell_x0 + static_cast<int>(ix);
        const int gy = cell_y0 + static_cast<int>(iy);
        // Unknown behind the robot (gx < 2), known and smooth elsewhere.
        layer->data.push_back(gx < 2 ? kNaNf : 0.01f * static_cast<float>(gx * gx + 3 * gy) + 0.1f);
      }
    }
    layer->data[layer->data.size() / 2] += change;
    m.layers.push_back(std::move(layer));
  }
  f.payload.Set(std::move(m));
  return f;
}

fb::FrameT cloud(std::uint64_t seq, int points) {
  fb::FrameT f;
  f.version = io::kFormatVersion;
  f.seq = seq;
  f.stamp = 0.0025 * static_cast<double>(seq);
  f.source = "simulate";
  fb::PointCloudT c;
  c.sensor = "depth_camera";
  c.sensor_pose = std::make_unique<fb::Pose>(fb::Vec3(0.4, 0.0, 0.5), fb::Quat(1, 0, 0, 0));
  for (int i = 0; i < points; ++i) {
    c.points.push_back(0.01f * static_cast<float>(i) - 0.3f);
    c.points.push_back(std::sin(0.1f * static_cast<float>(i)));
    c.points.push_back(1.5f + 0.001f * static_cast<float>(i % 7));
  }
  c.noise = std::make_unique<fb::SensorNoiseT>();
  f.payload.Set(std::move(c));
  return f;
}

// A run's worth of big frames: a first map, the same map after moving by whole cells (and a
// changed cell), another source's map, a map of another resolution, clouds, small frames.
std::vector<io::Frame> runFrames() {
  std::vector<io::Frame> frames;
  frames.push_back(test::pack(test::robotStateObject(0)));
  frames.push_back(test::pack(cloud(0, 40)));
  frames.push_back(test::pack(movingMap(0, 0, -3, 8, 6, 0.0f)));
  frames.push_back(test::pack(movingMap(0, 0, -3, 8, 6, 0.0f, "map-fuse")));
  frames.push_back(test::pack(test::robotStateObject(1)));
  frames.push_back(test::pack(movingMap(20, 1, -3, 8, 6, 0.5f)));
  frames.push_back(test::pack(movingMap(40, 3, -2, 8, 6, 0.0f)));
  frames.push_back(test::pack(cloud(40, 25)));
  frames.push_back(test::pack(movingMap(60, 3, -2, 8, 6, 0.0f, "map-score", 0.05)));
  frames.push_back(test::pack(movingMap(60, 2, -3, 8, 6, 0.25f, "map-fuse")));
  frames.push_back(test::pack(test::robotStateObject(2)));
  return frames;
}

std::string storedStream(const std::vector<io::Frame>& frames, int zstd_level) {
  test::MemoryFd out;
  {
    io::Writer w(out.fd(), Encoding::Binary);
    if (zstd_level > 0) w.compress(zstd_level);
    w.storeDeltas();
    for (const io::Frame& f : frames) w.write(f);
    w.finish();
  }
  return out.contents();
}

// The frames of a stored (uncompressed) stream as their raw bytes, unrestored.
std::vector<std::string> rawFrames(const std::string& stream) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at + 4 <= stream.size()) {
    std::uint32_t n;
    std::memcpy(&n, stream.data() + at, 4);
    out.push_back(stream.substr(at, 4 + n));
    at += 4 + n;
  }
  return out;
}

std::string join(const std::vector<std::string>& parts) {
  std::string s;
  for (const auto& p : parts) s += p;
  return s;
}

TEST(DeltaFrames, RestoreEveryFrameByteForByte) {
  const auto frames = runFrames();
  for (int level : {0, 3}) {
    const auto read = test::decode(storedStream(frames, level));
    ASSERT_EQ(read.size(), frames.size()) << level;
    for (std::size_t i = 0; i < frames.size(); ++i)
      EXPECT_EQ(test::bytesOf(read[i]), test::bytesOf(frames[i]))
          << "level " << level << " frame " << i;
  }
}

TEST(DeltaFrames, OnlyMapsAndCloudsAreStoredAsDeltaFrames) {
  const auto frames = runFrames();
  const auto raw = rawFrames(storedStream(frames, 0));
  ASSERT_EQ(raw.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const bool big = frames[i].type() == fb::Payload::ElevationMap ||
                     frames[i].type() == fb::Payload::PointCloud;
    EXPECT_EQ(raw[i].substr(8, 4), big ? "STRX" : "STRD") << i;
    EXPECT_EQ(raw[i].size(), frames[i].bytes().size() + (big ? io::kDeltaTrailerSize : 0)) << i;
    if (!big) {
      EXPECT_EQ(raw[i], test::bytesOf(frames[i])) << i;
    }
  }
  // A JSON record has no delta frames: storeDeltas() leaves it alone.
  test::MemoryFd out;
  {
    io::Writer w(out.fd(), Encoding::Json);
    w.storeDeltas();
    for (const io::Frame& f : frames) w.write(f);
    w.finish();
  }
  EXPECT_EQ(out.contents(), test::encode(frames, Encoding::Json));
}

// The documented rule, computed here: the stored words of the second map are its words XOR the
// first map's words one cell to the right (it moved by dx = +1), in byte planes; the trailer
// names the first map and carries zlib's CRC-32 of the original FlatBuffer.
TEST(DeltaFrames, StoredMapFollowsTheDocumentedRule) {
  const io::Frame first = test::pack(movingMap(0, 0, -3, 8, 6, 0.0f));
  const io::Frame second = test::pack(movingMap(20, 1, -3, 8, 6, 0.5f));
  const auto raw = rawFrames(storedStream({first, second}, 0));
  ASSERT_EQ(raw.size(), 2u);
  const std::string& stored = raw[1];
  const std::string original = test::bytesOf(second);
  // Everything outside the layers' data is the original's, except length and identifier.
  const fb::ElevationMap& map = *second.payload<fb::ElevationMap>();
  const fb::ElevationMap& ref = *first.payload<fb::ElevationMap>();
  std::string expected = original;
  const std::uint32_t length = static_cast<std::uint32_t>(original.size() - 4 + 16);
  std::memcpy(expected.data(), &length, 4);
  std::memcpy(expected.data() + 8, "STRX", 4);
  const std::size_t n = 8 * 6;
  for (std::size_t l = 0; l < 3; ++l) {
    const auto* data = map.layers()->Get(static_cast<flatbuffers::uoffset_t>(l))->data();
    const auto* ref_data = ref.layers()->Get(static_cast<flatbuffers::uoffset_t>(l))->data();
    const std::size_t at =
        reinterpret_cast<const std::uint8_t*>(data->Data()) - second.bytes().data();
    for (std::size_t iy = 0; iy < 6; ++iy) {
      for (std::size_t ix = 0; ix < 8; ++ix) {
        const std::uint32_t pred =
            ix + 1 < 8 ? bitsOf(ref_data->Get(ix + 1 + 8 * iy)) : 0x7fc00000u;
        const std::uint32_t w = bitsOf(data->Get(ix + 8 * iy)) ^ pred;
        for (std::size_t b = 0; b < 4; ++b)
          expected[at + b * n + ix + 8 * iy] = static_cast<char>((w >> (8 * b)) & 0xff);
      }
    }
  }
  const std::uint64_t ref_seq = 0;
  const auto crc = [](const std::string& frame) {
    return static_cast<std::uint32_t>(::crc32(0L, reinterpret_cast<const Bytef*>(frame.data() + 4),
                                              static_cast<uInt>(frame.size() - 4)));
  };
  const std::uint32_t ref_crc = crc(test::bytesOf(first));
  const std::uint32_t own_crc = crc(original);
  expected.append(reinterpret_cast<const char*>(&ref_seq), 8);
  expected.append(reinterpret_cast<const char*>(&ref_crc), 4);
  expected.append(reinterpret_cast<const char*>(&own_crc), 4);
  EXPECT_EQ(stored, expected);
  // The first map had no reference: all ones, CRC 0.
  EXPECT_EQ(raw[0].substr(raw[0].size() - 16, 12), std::string(8, '\xff') + std::string(4, '\0'));
}

TEST(DeltaFrames, StoredCloudFollowsTheDocumentedRule) {
  const io::Frame c = test::pack(cloud(3, 5));
  const auto raw = rawFrames(storedStream({c}, 0));
  ASSERT_EQ(raw.size(), 1u);
  const auto* points = c.payload<fb::PointCloud>()->points();
  const std::size_t at = reinterpret_cast<const std::uint8_t*>(points->Data()) - c.bytes().data();
  const std::size_t n = points->size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t w =
        bitsOf(points->Get(static_cast<flatbuffers::uoffset_t>(i))) ^
        (i >= 3 ? bitsOf(points->Get(static_cast<flatbuffers::uoffset_t>(i - 3))) : 0u);
    for (std::size_t b = 0; b < 4; ++b)
      EXPECT_EQ(static_cast<std::uint8_t>(raw[0][at + b * n + i]), (w >> (8 * b)) & 0xff)
          << i << " " << b;
  }
}

// What the prediction is for: maps that move by whole cells while their known cells change
// in the low mantissa bits (as fused heights do) cost zstd less than half of what the same
// maps cost without delta frames (LZ matching alone finds nothing: every word changed).
TEST(DeltaFrames, MovingMapsCostLessThanHalf) {
  std::vector<io::Frame> maps;
  for (std::uint32_t k = 0; k < 6; ++k) {
    fb::FrameT f = movingMap(20 * k, static_cast<int>(k), -40, 120, 80, 0.0f);
    for (auto& layer : f.payload.AsElevationMap()->layers) {
      for (std::size_t i = 0; i < layer->data.size(); ++i) {
        const std::uint32_t gx = static_cast<std::uint32_t>(i % 120) + k;
        const std::uint32_t gy = static_cast<std::uint32_t>(i / 120);
        std::uint32_t bits = bitsOf(layer->data[i]);
        if (std::isnan(layer->data[i])) continue;
        // A place's own mantissa (fixed), then this map's change of its low bits.
        bits ^= ((gx * 2654435761u) ^ (gy * 40503u)) & 0x7fff00u;
        bits ^= ((gx * 97u + gy * 31u + k * 7919u) * 2246822519u) >> 24;
        std::memcpy(&layer->data[i], &bits, 4);
      }
    }
    maps.push_back(test::pack(f));
  }
  test::MemoryFd plain;
  {
    io::Writer w(plain.fd(), Encoding::Binary);
    w.compress(3);
    for (const io::Frame& f : maps) w.write(f);
    w.finish();
  }
  const std::size_t with_deltas = storedStream(maps, 3).size();
  EXPECT_LT(with_deltas, plain.contents().size() / 2)
      << with_deltas << " bytes with delta frames, " << plain.contents().size() << " without";
}

void expectMalformed(const std::string& stream, const std::string& reason_part) {
  try {
    test::decode(stream);
    ADD_FAILURE() << "no error, expected one with: " << reason_part;
  } catch (const io::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(reason_part), std::string::npos) << e.what();
  }
}

TEST(DeltaFrames, ACorruptDeltaIsMalformed) {
  const auto frames = runFrames();
  auto raw = rawFrames(storedStream(frames, 0));
  // One bit of the second map-score map's layer data (frame 5): its CRC-32 no longer matches.
  {
    auto bad = raw;
    const auto* data = frames[5].payload<fb::ElevationMap>()->layers()->Get(1)->data();
    const std::size_t at =
        reinterpret_cast<const std::uint8_t*>(data->Data()) - frames[5].bytes().data();
    bad[5][at + 7] ^= 0x04;
    expectMalformed(join(bad), "restored map's CRC-32");
  }
  // The first map dropped: the next one's reference is missing.
  {
    auto bad = raw;
    bad.erase(bad.begin() + 2);
    expectMalformed(join(bad), "no map from \"map-score\" came before it");
  }
  // The maps of one source swapped: the reference is not the previous map.
  {
    auto bad = raw;
    std::swap(bad[5], bad[6]);
    expectMalformed(join(bad), "predicted from the map of tick 20, but the previous map");
  }
  // A corrupt trailer CRC, a cloud's bits, a truncated delta frame.
  {
    auto bad = raw;
    bad[1][bad[1].size() - 1] ^= 0x80;
    expectMalformed(join(bad), "restored cloud's CRC-32");
  }
  {
    auto bad = raw;
    std::string tiny = bad[1].substr(0, 12);
    const std::uint32_t n = 8;
    std::memcpy(tiny.data(), &n, 4);
    bad[1] = tiny;
    expectMalformed(join(bad), "too small");
  }
  // A delta frame of a type that never is one.
  {
    auto bad = raw;
    std::string s = bad[0];
    std::memcpy(s.data() + 8, "STRX", 4);
    s += std::string(16, '\xff');
    const std::uint32_t n = static_cast<std::uint32_t>(s.size() - 4);
    std::memcpy(s.data(), &n, 4);
    bad[4] = s;
    expectMalformed(join(bad), "only ElevationMap and PointCloud");
  }
}

TEST(DeltaFrames, GoldenStreamPinsTheFormat) {
  const std::string path = STRIDE_SOURCE_DIR "/tests/io/data/delta-frames.strd";
  const auto frames = runFrames();
  const std::string stored = storedStream(frames, 0);
  if (std::getenv("STRIDE_UPDATE_DELTA_GOLDEN") != nullptr) {
    std::ofstream(path, std::ios::binary) << stored;
  }
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path << " (STRIDE_UPDATE_DELTA_GOLDEN=1 writes it)";
  std::stringstream golden;
  golden << in.rdbuf();
  EXPECT_EQ(stored, golden.str()) << "the encoder no longer writes the committed stream";
  const auto read = test::decode(golden.str());
  ASSERT_EQ(read.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i)
    EXPECT_EQ(test::bytesOf(read[i]), test::bytesOf(frames[i])) << i;
}

}  // namespace
}  // namespace stride
