// checkFrame tests: hand-built buffers (raw FlatBufferBuilder, bypassing every check) with
// one defect each; the expected reason and field path are written from the schema by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sample_frames.hpp"
#include "stride/io/frame_check.hpp"
#include "stride/io/utf8.hpp"

namespace stride {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// checkFrame wants the frame where a Reader puts it: in 16-byte aligned storage (the
// builder's own buffer is only aligned relative to its end).
std::string check(const flatbuffers::FlatBufferBuilder& fbb) {
  io::AlignedBytes bytes;
  bytes.assign(fbb.GetBufferPointer(), fbb.GetSize());
  return io::checkFrame({bytes.data(), bytes.size()});
}

// Finishes a frame around `payload` without any check and returns checkFrame's verdict.
template <class T>
std::string verdict(flatbuffers::FlatBufferBuilder& fbb, flatbuffers::Offset<T> payload,
                    double stamp = 0.0, std::uint16_t version = 1) {
  const auto frame = fb::CreateFrame(fbb, version, stamp, 0, 0, 0.0,
                                     fb::PayloadTraits<T>::enum_value, payload.Union());
  fb::FinishSizePrefixedFrameBuffer(fbb, frame);
  return check(fbb);
}

TEST(FrameCheck, SampleFramesPass) {
  for (const fb::FrameT& f : test::sampleFrameObjects()) {
    flatbuffers::FlatBufferBuilder fbb;
    fbb.FinishSizePrefixed(fb::Frame::Pack(fbb, &f), fb::FrameIdentifier());
    EXPECT_EQ(check(fbb), "");
  }
}

TEST(FrameCheck, NonFiniteInsideNestedTablesAndStructsIsFoundWithItsPath) {
  {
    flatbuffers::FlatBufferBuilder fbb;
    std::vector<flatbuffers::Offset<fb::FootState>> feet;
    for (int i = 0; i < 3; ++i) {
      fb::Vec3 p(0, 0, i == 2 ? kInf : 0.0);
      feet.push_back(fb::CreateFootState(fbb, true, &p));
    }
    EXPECT_EQ(verdict(fbb, fb::CreateRobotStateDirect(fbb, nullptr, nullptr, nullptr, nullptr,
                                                      nullptr, &feet)),
              "Infinity at payload.feet[2].position.z, a field that must be finite");
  }
  {
    flatbuffers::FlatBufferBuilder fbb;
    fb::Pose pose(fb::Vec3(0, 0, 0), fb::Quat(kNaN, 0, 0, 0));
    EXPECT_EQ(verdict(fbb, fb::CreateRobotStateDirect(fbb, &pose)),
              "NaN at payload.base_pose.orientation.w, a field that must be finite");
  }
  {
    flatbuffers::FlatBufferBuilder fbb;
    std::vector<fb::Interval> contacts{fb::Interval(0, 1), fb::Interval(-kInf, 2)};
    std::vector<flatbuffers::Offset<fb::LegSchedule>> legs{
        fb::CreateLegScheduleDirect(fbb, false, 0.0, &contacts)};
    EXPECT_EQ(verdict(fbb, fb::CreateContactScheduleDirect(fbb, nullptr, 0, 0, 0, &legs)),
              "-Infinity at payload.legs[0].contacts[1].start, a field that must be finite");
  }
  {
    flatbuffers::FlatBufferBuilder fbb;
    EXPECT_EQ(verdict(fbb, fb::CreateEvent(fbb), kNaN),
              "NaN at stamp, a field that must be finite");
  }
}

TEST(FrameCheck, NonfiniteAttributeAllowsNaNBelowTheField) {
  // LegFoothold.edge is (nonfinite): NaN in its struct members is fine; in `lip` it is not.
  flatbuffers::FlatBufferBuilder fbb;
  fb::Vec3 nan3(kNaN, kNaN, kNaN);
  fb::Vec3 ok(0, 0, 0);
  std::vector<flatbuffers::Offset<fb::LegFoothold>> legs{
      fb::CreateLegFoothold(fbb, 0.1, &ok, &ok, &nan3, &ok, &ok)};
  EXPECT_EQ(verdict(fbb, fb::CreateFootholdsDirect(fbb, nullptr, &legs)), "");

  flatbuffers::FlatBufferBuilder fbb2;
  std::vector<flatbuffers::Offset<fb::LegFoothold>> legs2{
      fb::CreateLegFoothold(fbb2, 0.1, &ok, &nan3, &ok, &ok, &ok)};
  EXPECT_EQ(verdict(fbb2, fb::CreateFootholdsDirect(fbb2, nullptr, &legs2)),
            "NaN at payload.legs[0].lip.x, a field that must be finite");
}

TEST(FrameCheck, MapLayersMayHoldNaNButPointsMayNot) {
  flatbuffers::FlatBufferBuilder fbb;
  std::vector<float> data{1.0f, std::nanf(""), 2.0f, 3.0f};
  std::vector<flatbuffers::Offset<fb::MapLayer>> layers{
      fb::CreateMapLayerDirect(fbb, "elevation", &data)};
  EXPECT_EQ(verdict(fbb, fb::CreateElevationMapDirect(fbb, 0.1, 2, 2, nullptr, &layers)), "");

  flatbuffers::FlatBufferBuilder fbb2;
  std::vector<float> points(3 * 700, 0.5f);
  points[3 * 600 + 1] = std::numeric_limits<float>::infinity();  // not in the first block
  EXPECT_EQ(verdict(fbb2, fb::CreatePointCloudDirect(fbb2, nullptr, nullptr, nullptr, &points)),
            "Infinity at payload.points[1801], a field that must be finite");
}

// The schema keys layers by name, so a reader may binary-search them and the JSON parser
// re-sorts them: an unsorted list hides a layer from the one and changes in a round trip through
// the other (the fuzzer found such a map passing the check).
TEST(FrameCheck, MapLayersMustBeSortedByNameWithoutRepeats) {
  std::vector<float> data(6, 0.0f);
  const auto map_with = [&](flatbuffers::FlatBufferBuilder& fbb, std::vector<const char*> names) {
    std::vector<flatbuffers::Offset<fb::MapLayer>> layers;
    for (const char* n : names) layers.push_back(fb::CreateMapLayerDirect(fbb, n, &data));
    // Not the ...Direct() creator: it sorts keyed tables itself.
    return fb::CreateElevationMap(fbb, 0.1, 3, 2, nullptr, fbb.CreateVector(layers));
  };
  flatbuffers::FlatBufferBuilder sorted;
  EXPECT_EQ(verdict(sorted, map_with(sorted, {"Variance", "elevation", "normal_x"})), "");
  flatbuffers::FlatBufferBuilder unsorted;  // byte order: upper case sorts first
  EXPECT_EQ(verdict(unsorted, map_with(unsorted, {"elevation", "Variance"})),
            "payload.layers[1] \"Variance\" is not after \"elevation\": layers must be sorted by "
            "name, without repeats");
  flatbuffers::FlatBufferBuilder repeated;
  EXPECT_EQ(verdict(repeated, map_with(repeated, {"elevation", "elevation"})),
            "payload.layers[1] \"elevation\" is not after \"elevation\": layers must be sorted "
            "by name, without repeats");
}

TEST(FrameCheck, ArraySizesOfTheZeroCopyViews) {
  flatbuffers::FlatBufferBuilder fbb;
  std::vector<float> data(5, 0.0f);
  std::vector<flatbuffers::Offset<fb::MapLayer>> layers{fb::CreateMapLayerDirect(fbb, "a", &data),
                                                        fb::CreateMapLayerDirect(fbb, "b")};
  EXPECT_EQ(verdict(fbb, fb::CreateElevationMapDirect(fbb, 0.1, 3, 2, nullptr, &layers)),
            "payload.layers[0].data has 5 values, nx * ny = 6");

  flatbuffers::FlatBufferBuilder fbb2;
  std::vector<float> points(7, 0.0f);
  EXPECT_EQ(verdict(fbb2, fb::CreatePointCloudDirect(fbb2, nullptr, nullptr, nullptr, &points)),
            "payload.points has 7 values, not a multiple of 3 (x, y, z per point)");

  flatbuffers::FlatBufferBuilder fbb3;
  std::vector<float> heights(5, 0.0f);
  EXPECT_EQ(verdict(fbb3, fb::CreateTerrainDirect(fbb3, 0.02, 3, 2, nullptr, &heights)),
            "payload.heights has 5 values, nx * ny = 6");
}

TEST(FrameCheck, EnumValuesMustBeNamed) {
  flatbuffers::FlatBufferBuilder fbb;
  EXPECT_EQ(verdict(fbb, fb::CreateEvent(fbb, static_cast<fb::EventLevel>(7))),
            "7 is not a value of enum EventLevel at payload.level");
}

TEST(FrameCheck, UnknownOrMissingPayload) {
  {
    flatbuffers::FlatBufferBuilder fbb;
    const auto e = fb::CreateEvent(fbb);
    fb::FinishSizePrefixedFrameBuffer(
        fbb, fb::CreateFrame(fbb, 1, 0, 0, 0, 0, static_cast<fb::Payload>(99), e.Union()));
    EXPECT_EQ(check(fbb), "unknown payload type 99");
  }
  {
    flatbuffers::FlatBufferBuilder fbb;
    fb::FinishSizePrefixedFrameBuffer(fbb,
                                      fb::CreateFrame(fbb, 1, 0, 0, 0, 0, fb::Payload::Footholds));
    EXPECT_EQ(check(fbb), "payload_type is Footholds but the payload is missing");
  }
}

TEST(FrameCheck, StringsMustBeUtf8) {
  flatbuffers::FlatBufferBuilder fbb;
  EXPECT_EQ(verdict(fbb, fb::CreateEventDirect(fbb, fb::EventLevel::Info, "ok", "caf\xe9")),
            "invalid UTF-8 at byte 3 of string payload.text");
}

TEST(FrameCheck, NewerVersionIsRejected) {
  flatbuffers::FlatBufferBuilder fbb;
  EXPECT_EQ(verdict(fbb, fb::CreateEvent(fbb), 0.0, 2),
            "format version 2 is newer than this reader's (1)");
}

TEST(Utf8, AcceptsValidAndRejectsInvalidSequences) {
  // Reference: RFC 3629's table of well-formed byte sequences.
  EXPECT_FALSE(io::firstInvalidUtf8("plain ascii"));
  EXPECT_FALSE(io::firstInvalidUtf8("\xc3\xa9 \xe2\x82\xac \xf0\x9f\xa6\xbf \xf4\x8f\xbf\xbf"));
  EXPECT_EQ(io::firstInvalidUtf8("ab\xc0\xaf"), 2u);         // overlong '/'
  EXPECT_EQ(io::firstInvalidUtf8("\xed\xa0\x80"), 0u);       // surrogate U+D800
  EXPECT_EQ(io::firstInvalidUtf8("x\xf4\x90\x80\x80"), 1u);  // above U+10FFFF
  EXPECT_EQ(io::firstInvalidUtf8("\xe2\x82"), 0u);           // truncated
  EXPECT_EQ(io::firstInvalidUtf8("\x80"), 0u);               // lone continuation
}

}  // namespace
}  // namespace stride
