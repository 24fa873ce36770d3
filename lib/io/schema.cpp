#include "stride/io/schema.hpp"

#include <algorithm>
#include <stdexcept>

#include <flatbuffers/reflection.h>

namespace stride::formats {
extern const char kSchemaText[];
extern const std::size_t kSchemaTextSize;
extern const std::uint8_t kSchemaBfbs[];
extern const std::size_t kSchemaBfbsSize;
}  // namespace stride::formats

namespace stride::io {

static_assert(FLATBUFFERS_LITTLEENDIAN, "stride reads FlatBuffers in place: little-endian only");

std::string_view schemaText() {
  return {formats::kSchemaText, formats::kSchemaTextSize};
}

std::span<const std::uint8_t> schemaBinary() {
  return {formats::kSchemaBfbs, formats::kSchemaBfbsSize};
}

const reflection::Schema& reflectionSchema() {
  return SchemaIndex::get().schema();
}

std::string_view payloadName(fb::Payload type) {
  const auto value = static_cast<std::size_t>(type);
  if (value > static_cast<std::size_t>(fb::Payload::MAX)) return "?";
  return fb::EnumNamesPayload()[value];
}

std::optional<fb::Payload> payloadFromName(std::string_view name) {
  for (fb::Payload t : fb::EnumValuesPayload()) {
    if (payloadName(t) == name) return t;
  }
  return std::nullopt;
}

const std::vector<fb::Payload>& payloadTypes() {
  static const std::vector<fb::Payload> types = [] {
    std::vector<fb::Payload> v;
    for (fb::Payload t : fb::EnumValuesPayload()) {
      if (t != fb::Payload::NONE) v.push_back(t);
    }
    return v;
  }();
  return types;
}

std::string payloadNameList() {
  std::string s;
  for (fb::Payload t : payloadTypes()) {
    if (!s.empty()) s += ", ";
    s += payloadName(t);
  }
  return s;
}

const FieldInfo* ObjectInfo::find(std::string_view field_name) const {
  for (const FieldInfo& f : fields) {
    if (f.name == field_name) return &f;
  }
  return nullptr;
}

namespace {

std::string_view shortName(const flatbuffers::String* full) {
  std::string_view s = full->string_view();
  const auto dot = s.rfind('.');
  return dot == std::string_view::npos ? s : s.substr(dot + 1);
}

bool hasAttribute(const reflection::Field& f, std::string_view key) {
  if (f.attributes() == nullptr) return false;
  for (const reflection::KeyValue* kv : *f.attributes()) {
    if (kv->key()->string_view() == key) return true;
  }
  return false;
}

}  // namespace

const SchemaIndex& SchemaIndex::get() {
  static const SchemaIndex index;
  return index;
}

SchemaIndex::SchemaIndex() {
  flatbuffers::Verifier verifier(formats::kSchemaBfbs, formats::kSchemaBfbsSize);
  if (!reflection::VerifySchemaBuffer(verifier)) {
    throw std::logic_error("embedded reflection schema does not verify");
  }
  schema_ = reflection::GetSchema(formats::kSchemaBfbs);
  const auto* objects = schema_->objects();
  objects_.resize(objects->size());
  for (flatbuffers::uoffset_t i = 0; i < objects->size(); ++i) {
    const reflection::Object* o = objects->Get(i);
    ObjectInfo& info = objects_[i];
    info.object = o;
    info.name = shortName(o->name());
    info.is_struct = o->is_struct();
    info.bytesize = static_cast<std::size_t>(o->bytesize());
    for (const reflection::Field* f : *o->fields()) {
      if (f->deprecated()) continue;
      FieldInfo fi;
      fi.field = f;
      fi.name = f->name()->string_view();
      fi.base = f->type()->base_type();
      fi.element = f->type()->element();
      fi.index = f->type()->index();
      fi.offset = f->offset();
      fi.fixed_length = f->type()->fixed_length();
      fi.nonfinite = hasAttribute(*f, "nonfinite");
      fi.optional = f->optional();
      fi.is_union_type = fi.base == reflection::UType;
      if (fi.base == reflection::Vector &&
          (fi.element == reflection::Union || fi.element == reflection::UType)) {
        // Vectors of unions would need a second walker path; the stream schema has none.
        throw std::logic_error("vectors of unions are not supported: " + std::string(fi.name));
      }
      info.fields.push_back(fi);
    }
    // Reflection sorts fields by name; the JSON form and CSV headers use schema order.
    std::sort(info.fields.begin(), info.fields.end(),
              [](const FieldInfo& a, const FieldInfo& b) { return a.field->id() < b.field->id(); });
    for (FieldInfo& fi : info.fields) {
      if (fi.base != reflection::Union) continue;
      const std::string type_name = std::string(fi.name) + flatbuffers::UnionTypeFieldSuffix();
      for (const FieldInfo& other : info.fields) {
        if (other.name == type_name) fi.union_type = &other;
      }
      if (fi.union_type == nullptr)
        throw std::logic_error("union without type field: " + type_name);
    }
  }
  const std::string_view root_name = schema_->root_table()->name()->string_view();
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].object->name()->string_view() == root_name) root_ = static_cast<int>(i);
  }
}

const ObjectInfo* SchemaIndex::objectByName(std::string_view name) const {
  for (const ObjectInfo& o : objects_) {
    if (o.name == name || o.object->name()->string_view() == name) return &o;
  }
  return nullptr;
}

const reflection::Enum& SchemaIndex::enumAt(int index) const {
  return *schema_->enums()->Get(static_cast<flatbuffers::uoffset_t>(index));
}

const char* SchemaIndex::enumValueName(int enum_index, std::int64_t value) const {
  const reflection::EnumVal* v = enumAt(enum_index).values()->LookupByKey(value);
  return v == nullptr ? nullptr : v->name()->c_str();
}

int SchemaIndex::unionMemberObject(int enum_index, std::int64_t value) const {
  if (value == 0) return -1;
  const reflection::EnumVal* v = enumAt(enum_index).values()->LookupByKey(value);
  if (v == nullptr || v->union_type() == nullptr) return -1;
  return v->union_type()->index();
}

std::size_t SchemaIndex::elementSize(const FieldInfo& f) const {
  if (f.element == reflection::Obj) {
    const ObjectInfo& o = object(f.index);
    return o.is_struct ? o.bytesize : sizeof(flatbuffers::uoffset_t);
  }
  return flatbuffers::GetTypeSize(f.element);
}

}  // namespace stride::io
