#pragma once
// The stream schema (formats/frame.fbs) as the binaries carry it: the text for FlatBuffers'
// JSON parser and the binary reflection schema (.bfbs) from which the JSON emitter, the
// semantic check and `frames csv` walk any payload generically. Everything here is built once,
// on first use, and read-only afterwards.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <flatbuffers/reflection_generated.h>

#include "stride/formats/frame_generated.h"

namespace stride::io {

// Stream format version this build writes and the newest it reads (Frame.version).
inline constexpr std::uint16_t kFormatVersion = 1;
// Default limit on one frame: binary length prefix or JSON line length (bytes).
inline constexpr std::size_t kDefaultMaxFrameSize = std::size_t{256} << 20;
// FlatBuffers cannot address more than 2^31 - 1 bytes, so a larger limit is meaningless.
inline constexpr std::size_t kMaxFrameSizeCeiling = 0x7fffffff;

// The schema text, NUL-terminated, and the verified reflection schema.
std::string_view schemaText();
const reflection::Schema& reflectionSchema();
// The reflection schema's bytes (`flatc --binary --schema` of formats/frame.fbs), e.g. for an
// MCAP Schema record.
std::span<const std::uint8_t> schemaBinary();

// Payload names as written in JSON ("RobotState"); NONE has the name "NONE".
std::string_view payloadName(fb::Payload type);
std::optional<fb::Payload> payloadFromName(std::string_view name);
// Every payload type of the union (without NONE), in schema order.
const std::vector<fb::Payload>& payloadTypes();
// "RobotModel, RobotState, ..." for error messages.
std::string payloadNameList();

// A field of the reflection schema with what the generic walkers need precomputed.
struct FieldInfo {
  const reflection::Field* field = nullptr;
  std::string_view name;
  reflection::BaseType base = reflection::None;     // the field's own type
  reflection::BaseType element = reflection::None;  // vector/array element type
  int index = -1;            // object index (Obj, vectors of Obj) or enum index (enums, unions)
  std::uint16_t offset = 0;  // vtable offset (tables) or byte offset (structs)
  std::uint16_t fixed_length = 0;  // fixed-size arrays inside structs
  bool nonfinite = false;          // (nonfinite): NaN and infinities allowed below this field
  bool optional = false;           // optional scalar (`= null`)
  const FieldInfo* union_type = nullptr;  // for a Union field: its `<name>_type` field
  bool is_union_type = false;             // the `<name>_type` field of a union
};

struct ObjectInfo {
  const reflection::Object* object = nullptr;
  std::string_view name;  // without namespace ("RobotState")
  bool is_struct = false;
  std::size_t bytesize = 0;
  std::vector<FieldInfo> fields;  // schema (id) order, deprecated fields left out
  const FieldInfo* find(std::string_view field_name) const;
};

// Index over the reflection schema: objects by index, field lists in schema order.
class SchemaIndex {
 public:
  static const SchemaIndex& get();
  const reflection::Schema& schema() const { return *schema_; }
  const ObjectInfo& object(int index) const { return objects_[static_cast<std::size_t>(index)]; }
  const ObjectInfo& root() const { return object(root_); }
  const ObjectInfo* objectByName(std::string_view name) const;  // "RobotState" or full name
  const reflection::Enum& enumAt(int index) const;
  // Name of an enum value, or nullptr when the value is not part of the enum.
  const char* enumValueName(int enum_index, std::int64_t value) const;
  // Object index of a union member, or -1 for NONE and values outside the union.
  int unionMemberObject(int enum_index, std::int64_t value) const;
  // Byte size of one element of a vector or array field in its buffer.
  std::size_t elementSize(const FieldInfo& f) const;

 private:
  SchemaIndex();
  const reflection::Schema* schema_ = nullptr;
  std::vector<ObjectInfo> objects_;
  int root_ = -1;
};

}  // namespace stride::io
