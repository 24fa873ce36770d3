#include "stride/io/frame_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string_view>
#include <vector>

#include <flatbuffers/flatbuffers.h>
#include <flatbuffers/reflection.h>

#include "stride/io/scalar_value.hpp"
#include "stride/io/schema.hpp"
#include "stride/io/utf8.hpp"

namespace stride::io {

namespace {

using flatbuffers::Table;
using flatbuffers::uoffset_t;

// Index of the first NaN/Inf in n IEEE values of type U-bits: an exponent of all ones. Blocks
// are OR-reduced first so the common all-finite case is a tight, vectorizable loop.
template <class U>
std::optional<std::size_t> firstNonFinite(const std::uint8_t* data, std::size_t n, U exp_mask) {
  constexpr std::size_t kBlock = 256;
  for (std::size_t start = 0; start < n; start += kBlock) {
    const std::size_t end = std::min(n, start + kBlock);
    unsigned bad = 0;
    for (std::size_t i = start; i < end; ++i) {
      U bits;
      std::memcpy(&bits, data + i * sizeof(U), sizeof(U));
      bad |= static_cast<unsigned>((bits & exp_mask) == exp_mask);
    }
    if (bad != 0) {
      for (std::size_t i = start; i < end; ++i) {
        U bits;
        std::memcpy(&bits, data + i * sizeof(U), sizeof(U));
        if ((bits & exp_mask) == exp_mask) return i;
      }
    }
  }
  return std::nullopt;
}

std::optional<std::size_t> firstNonFinite(reflection::BaseType t, const std::uint8_t* data,
                                          std::size_t n) {
  if (t == reflection::Float) return firstNonFinite<std::uint32_t>(data, n, 0x7f800000u);
  return firstNonFinite<std::uint64_t>(data, n, 0x7ff0000000000000ull);
}

double readReal(reflection::BaseType t, const std::uint8_t* p) {
  if (t == reflection::Float) return flatbuffers::ReadScalar<float>(p);
  return flatbuffers::ReadScalar<double>(p);
}

const char* nonFiniteName(double v) {
  if (std::isnan(v)) return "NaN";
  return v > 0 ? "Infinity" : "-Infinity";
}

bool isBitFlags(const reflection::Enum& e) {
  if (e.attributes() == nullptr) return false;
  for (const reflection::KeyValue* kv : *e.attributes()) {
    if (kv->key()->string_view() == "bit_flags") return true;
  }
  return false;
}

// Walks a verified buffer along the reflection schema. The path of the current value is kept
// as a stack and only rendered into text when something is wrong.
class Checker {
 public:
  explicit Checker(const SchemaIndex& schema) : schema_(schema) {}

  bool table(const Table& t, const ObjectInfo& object, bool nonfinite_ok) {
    for (const FieldInfo& f : object.fields) {
      if (f.base == reflection::UType) continue;  // checked with its union
      if (!t.CheckField(f.offset)) continue;      // absent: the default applies
      Scope scope(*this, f.name);
      const bool nf = nonfinite_ok || f.nonfinite;
      if (flatbuffers::IsScalar(f.base)) {
        if (!scalar(f.base, t.GetAddressOf(f.offset), f.index, nf)) return false;
        continue;
      }
      switch (f.base) {
        case reflection::String: {
          if (!string(*t.GetPointer<const flatbuffers::String*>(f.offset))) return false;
          break;
        }
        case reflection::Obj: {
          const ObjectInfo& sub = schema_.object(f.index);
          if (sub.is_struct) {
            if (!structure(t.GetStruct<const std::uint8_t*>(f.offset), sub, nf)) return false;
          } else if (!table(*t.GetPointer<const Table*>(f.offset), sub, nf)) {
            return false;
          }
          break;
        }
        case reflection::Vector: {
          if (!vector(*t.GetPointer<const flatbuffers::VectorOfAny*>(f.offset), f, nf))
            return false;
          break;
        }
        case reflection::Union: {
          if (!unionValue(t, f, nf)) return false;
          break;
        }
        default:
          return fail("unsupported field type");
      }
    }
    return true;
  }

  bool unionValue(const Table& t, const FieldInfo& f, bool nonfinite_ok) {
    const auto type = t.GetField<std::uint8_t>(f.union_type->offset, 0);
    if (type == 0) return fail(std::string(f.union_type->name) + " is NONE but a value is present");
    const int object = schema_.unionMemberObject(f.index, type);
    if (object < 0) {
      return fail("unknown " + std::string(f.union_type->name) + " " + std::to_string(type));
    }
    return table(*t.GetPointer<const Table*>(f.offset), schema_.object(object), nonfinite_ok);
  }

  bool structure(const std::uint8_t* p, const ObjectInfo& object, bool nonfinite_ok) {
    for (const FieldInfo& f : object.fields) {
      Scope scope(*this, f.name);
      const bool nf = nonfinite_ok || f.nonfinite;
      const std::uint8_t* fp = p + f.offset;
      if (flatbuffers::IsScalar(f.base)) {
        if (!scalar(f.base, fp, f.index, nf)) return false;
      } else if (f.base == reflection::Obj) {
        if (!structure(fp, schema_.object(f.index), nf)) return false;
      } else if (f.base == reflection::Array) {
        const std::size_t size = schema_.elementSize(f);
        for (std::size_t i = 0; i < f.fixed_length; ++i) {
          Index at(*this, i);
          const std::uint8_t* ep = fp + i * size;
          const bool ok = f.element == reflection::Obj ? structure(ep, schema_.object(f.index), nf)
                                                       : scalar(f.element, ep, f.index, nf);
          if (!ok) return false;
        }
      }
    }
    return true;
  }

  bool vector(const flatbuffers::VectorOfAny& v, const FieldInfo& f, bool nonfinite_ok) {
    const std::size_t n = v.size();
    const std::uint8_t* data = v.Data();
    if (flatbuffers::IsFloat(f.element)) {
      if (nonfinite_ok) return true;
      if (auto i = firstNonFinite(f.element, data, n)) {
        Index at(*this, *i);
        return nonFinite(readReal(f.element, data + *i * flatbuffers::GetTypeSize(f.element)));
      }
      return true;
    }
    if (flatbuffers::IsScalar(f.element)) {
      if (f.index < 0) return true;  // plain integers: nothing to check
      const std::size_t size = flatbuffers::GetTypeSize(f.element);
      for (std::size_t i = 0; i < n; ++i) {
        Index at(*this, i);
        if (!scalar(f.element, data + i * size, f.index, nonfinite_ok)) return false;
      }
      return true;
    }
    if (f.element == reflection::String) {
      for (std::size_t i = 0; i < n; ++i) {
        Index at(*this, i);
        const auto* s = flatbuffers::GetAnyVectorElemPointer<const flatbuffers::String>(&v, i);
        if (!string(*s)) return false;
      }
      return true;
    }
    if (f.element == reflection::Obj) {
      const ObjectInfo& sub = schema_.object(f.index);
      for (std::size_t i = 0; i < n; ++i) {
        Index at(*this, i);
        bool ok;
        if (sub.is_struct) {
          ok = structure(data + i * sub.bytesize, sub, nonfinite_ok);
        } else {
          ok = table(*flatbuffers::GetAnyVectorElemPointer<const Table>(&v, i), sub, nonfinite_ok);
        }
        if (!ok) return false;
      }
      return true;
    }
    return fail("unsupported vector element type");
  }

  bool scalar(reflection::BaseType t, const std::uint8_t* p, int enum_index, bool nonfinite_ok) {
    if (flatbuffers::IsFloat(t)) {
      const double v = readReal(t, p);
      if (!nonfinite_ok && !std::isfinite(v)) return nonFinite(v);
      return true;
    }
    if (enum_index >= 0 && t != reflection::UType) {
      const reflection::Enum& e = schema_.enumAt(enum_index);
      const std::int64_t v = readScalar(t, p).i;
      if (!isBitFlags(e) && schema_.enumValueName(enum_index, v) == nullptr) {
        return fail(
            std::to_string(v) + " is not a value of enum " +
            std::string(e.name()->string_view().substr(e.name()->string_view().rfind('.') + 1)) +
            " at " + path());
      }
    }
    return true;
  }

  bool string(const flatbuffers::String& s) {
    if (auto bad = firstInvalidUtf8(s.string_view())) {
      return fail("invalid UTF-8 at byte " + std::to_string(*bad) + " of string " + path());
    }
    return true;
  }

  bool nonFinite(double v) {
    return fail(std::string(nonFiniteName(v)) + " at " + path() + ", a field that must be finite");
  }

  bool fail(std::string reason) {
    error_ = std::move(reason);
    return false;
  }

  std::string path() const {
    std::string s;
    for (const Elem& e : path_) {
      if (e.name.data() != nullptr) {
        if (!s.empty()) s += '.';
        s += e.name;
      } else {
        s += '[';
        s += std::to_string(e.index);
        s += ']';
      }
    }
    return s;
  }

  const std::string& error() const { return error_; }

 private:
  struct Elem {
    std::string_view name;
    std::size_t index;
  };
  struct Scope {
    Scope(Checker& c, std::string_view name) : c_(c) { c_.path_.push_back({name, 0}); }
    ~Scope() { c_.path_.pop_back(); }
    Checker& c_;
  };
  struct Index {
    Index(Checker& c, std::size_t i) : c_(c) { c_.path_.push_back({{}, i}); }
    ~Index() { c_.path_.pop_back(); }
    Checker& c_;
  };

  const SchemaIndex& schema_;
  std::vector<Elem> path_;
  std::string error_;
};

// Sizes the zero-copy views (layerView, pointsView) rely on.
std::string checkArraySizes(const fb::Frame& frame) {
  if (const auto* map = frame.payload_as_ElevationMap()) {
    const std::uint64_t cells = std::uint64_t{map->nx()} * map->ny();
    if (map->layers() != nullptr) {
      for (uoffset_t i = 0; i < map->layers()->size(); ++i) {
        // The schema keys layers by name: a reader may binary-search them (FlatBuffers'
        // LookupByKey), to which an unsorted or repeated list hides a layer that is there, and
        // the JSON parser re-sorts them, so such a map would not survive a round trip.
        const auto* name = map->layers()->Get(i)->name();
        if (name == nullptr) return "payload.layers[" + std::to_string(i) + "] has no name";
        if (i > 0) {
          const auto* previous = map->layers()->Get(i - 1)->name();
          if (previous->string_view() >= name->string_view()) {
            return "payload.layers[" + std::to_string(i) + "] \"" + name->str() +
                   "\" is not after \"" + previous->str() +
                   "\": layers must be sorted by name, without repeats";
          }
        }
        const auto* data = map->layers()->Get(i)->data();
        const std::uint64_t n = data == nullptr ? 0 : data->size();
        if (n != cells) {
          return "payload.layers[" + std::to_string(i) + "].data has " + std::to_string(n) +
                 " values, nx * ny = " + std::to_string(cells);
        }
      }
    }
  }
  if (const auto* terrain = frame.payload_as_Terrain()) {
    const std::uint64_t nodes = std::uint64_t{terrain->nx()} * terrain->ny();
    const std::uint64_t n = terrain->heights() == nullptr ? 0 : terrain->heights()->size();
    if (n != nodes) {
      return "payload.heights has " + std::to_string(n) +
             " values, nx * ny = " + std::to_string(nodes);
    }
  }
  if (const auto* cloud = frame.payload_as_PointCloud()) {
    if (cloud->points() != nullptr && cloud->points()->size() % 3 != 0) {
      return "payload.points has " + std::to_string(cloud->points()->size()) +
             " values, not a multiple of 3 (x, y, z per point)";
    }
    if (cloud->pose_covariance() != nullptr && cloud->pose_covariance()->size() != 0 &&
        cloud->pose_covariance()->size() != 36) {
      return "payload.pose_covariance has " + std::to_string(cloud->pose_covariance()->size()) +
             " values, expected 0 or 36 (6 x 6)";
    }
  }
  return {};
}

std::string printableIdentifier(const std::uint8_t* id) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const unsigned char c = id[i];
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') {
      s += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      s += "\\x";
      s += hex[c >> 4];
      s += hex[c & 15];
    }
  }
  return s;
}

}  // namespace

std::string checkFrameContents(const fb::Frame& frame) {
  if (frame.version() > kFormatVersion) {
    return "format version " + std::to_string(frame.version()) + " is newer than this reader's (" +
           std::to_string(kFormatVersion) + ")";
  }
  const auto type = static_cast<unsigned>(frame.payload_type());
  if (type == 0) return "frame has no payload (payload_type NONE)";
  if (type > static_cast<unsigned>(fb::Payload::MAX)) {
    return "unknown payload type " + std::to_string(type);
  }
  if (frame.payload() == nullptr) {
    return "payload_type is " + std::string(payloadName(frame.payload_type())) +
           " but the payload is missing";
  }
  const SchemaIndex& schema = SchemaIndex::get();
  Checker checker(schema);
  if (!checker.table(*reinterpret_cast<const Table*>(&frame), schema.root(), false)) {
    return checker.error();
  }
  return checkArraySizes(frame);
}

std::string checkFrame(std::span<const std::uint8_t> bytes) {
  constexpr std::size_t kPrefix = sizeof(uoffset_t);
  // Root offset and identifier are the least a FlatBuffer with an identifier holds.
  constexpr std::size_t kMinimum = kPrefix + sizeof(uoffset_t) + flatbuffers::kFileIdentifierLength;
  if (bytes.size() < kMinimum) {
    return "frame of " + std::to_string(bytes.size() < kPrefix ? 0 : bytes.size() - kPrefix) +
           " bytes is too small for a FlatBuffer with an identifier (at least " +
           std::to_string(kMinimum - kPrefix) + ")";
  }
  const auto declared = flatbuffers::ReadScalar<uoffset_t>(bytes.data());
  if (declared != bytes.size() - kPrefix) {
    return "length prefix says " + std::to_string(declared) + " bytes, frame holds " +
           std::to_string(bytes.size() - kPrefix);
  }
  if (bytes.size() > kMaxFrameSizeCeiling) return "frame larger than FlatBuffers can address";
  const std::uint8_t* id = bytes.data() + kPrefix + sizeof(uoffset_t);
  if (std::memcmp(id, fb::FrameIdentifier(), flatbuffers::kFileIdentifierLength) != 0) {
    return "wrong file identifier \"" + printableIdentifier(id) + "\" (expected \"" +
           fb::FrameIdentifier() + "\")";
  }
  if (reinterpret_cast<std::uintptr_t>(bytes.data()) % 8 != 0) {
    return "internal: frame buffer not aligned";
  }
  flatbuffers::Verifier verifier(bytes.data(), bytes.size());
  if (!fb::VerifySizePrefixedFrameBuffer(verifier)) {
    return "FlatBuffers verifier rejected the frame (offsets or sizes out of bounds, or "
           "misaligned)";
  }
  return checkFrameContents(*flatbuffers::GetSizePrefixedRoot<fb::Frame>(bytes.data()));
}

}  // namespace stride::io
