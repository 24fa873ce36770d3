#include "foxglove_schemas.hpp"

namespace stride::viz {
namespace {

// Building blocks shared by the schemas (JSON Schema draft 07 text).
#define TIME \
  R"({"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}}})"
#define VEC3 \
  R"({"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}}})"
#define QUAT \
  R"({"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},"w":{"type":"number"}}})"
#define POSE R"({"type":"object","properties":{"position":)" VEC3 R"(,"orientation":)" QUAT "}}"
#define COLOR \
  R"({"type":"object","properties":{"r":{"type":"number"},"g":{"type":"number"},"b":{"type":"number"},"a":{"type":"number"}}})"

constexpr const char kFrameTransforms[] =
    R"({"$schema":"http://json-schema.org/draft-07/schema#","title":"foxglove.FrameTransforms",)"
    R"("description":"An array of FrameTransform messages","type":"object","properties":{)"
    R"("transforms":{"type":"array","items":{"title":"foxglove.FrameTransform","type":"object",)"
    R"("properties":{"timestamp":)" TIME R"(,"parent_frame_id":{"type":"string"},)"
    R"("child_frame_id":{"type":"string"},"translation":)" VEC3 R"(,"rotation":)" QUAT "}}}}}";

constexpr const char kSceneUpdate[] =
    R"({"$schema":"http://json-schema.org/draft-07/schema#","title":"foxglove.SceneUpdate",)"
    R"("description":"An update to the entities displayed in a 3D scene","type":"object",)"
    R"("properties":{"deletions":{"type":"array","items":{"type":"object","properties":{)"
    R"("timestamp":)" TIME R"(,"type":{"type":"integer"},"id":{"type":"string"}}}},)"
    R"("entities":{"type":"array","items":{"title":"foxglove.SceneEntity","type":"object",)"
    R"("properties":{"timestamp":)" TIME R"(,"frame_id":{"type":"string"},"id":{"type":"string"},)"
    R"("lifetime":)" TIME R"(,"frame_locked":{"type":"boolean"},)"
    R"("metadata":{"type":"array","items":{"type":"object","properties":{"key":{"type":"string"},)"
    R"("value":{"type":"string"}}}},)"
    R"("cubes":{"type":"array","items":{"type":"object","properties":{"pose":)" POSE
    R"(,"size":)" VEC3 R"(,"color":)" COLOR R"(}}},)"
    R"("spheres":{"type":"array","items":{"type":"object","properties":{"pose":)" POSE
    R"(,"size":)" VEC3 R"(,"color":)" COLOR R"(}}},)"
    R"("cylinders":{"type":"array","items":{"type":"object","properties":{"pose":)" POSE
    R"(,"size":)" VEC3 R"(,"bottom_scale":{"type":"number"},"top_scale":{"type":"number"},)"
    R"("color":)" COLOR R"(}}},)"
    R"("lines":{"type":"array","items":{"type":"object","properties":{)"
    R"("type":{"type":"integer","description":"0 LINE_STRIP, 1 LINE_LOOP, 2 LINE_LIST"},)"
    R"("pose":)" POSE R"(,"thickness":{"type":"number"},"scale_invariant":{"type":"boolean"},)"
    R"("points":{"type":"array","items":)" VEC3 R"(},"color":)" COLOR
    R"(,"colors":{"type":"array","items":)" COLOR
    R"(},"indices":{"type":"array","items":{"type":"integer"}}}}},)"
    R"("triangles":{"type":"array","items":{"type":"object","properties":{"pose":)" POSE
    R"(,"points":{"type":"array","items":)" VEC3 R"(},"color":)" COLOR
    R"(,"colors":{"type":"array","items":)" COLOR
    R"(},"indices":{"type":"array","items":{"type":"integer"}}}}},)"
    R"("arrows":{"type":"array"},"texts":{"type":"array"},"models":{"type":"array"}}}}}})";

constexpr const char kGrid[] =
    R"({"$schema":"http://json-schema.org/draft-07/schema#","title":"foxglove.Grid",)"
    R"("description":"A 2D grid of data","type":"object","properties":{"timestamp":)" TIME
    R"(,"frame_id":{"type":"string"},"pose":)" POSE
    R"(,"column_count":{"type":"integer","minimum":0},"cell_size":{"type":"object","properties":{)"
    R"("x":{"type":"number"},"y":{"type":"number"}}},"row_stride":{"type":"integer","minimum":0},)"
    R"("cell_stride":{"type":"integer","minimum":0},"fields":{"type":"array","items":{)"
    R"("type":"object","properties":{"name":{"type":"string"},"offset":{"type":"integer"},)"
    R"("type":{"type":"integer","description":"7 FLOAT32"}}}},)"
    R"("data":{"type":"string","contentEncoding":"base64"}}})";

#undef TIME
#undef VEC3
#undef QUAT
#undef POSE
#undef COLOR

}  // namespace

std::string_view frameTransformsSchema() {
  return kFrameTransforms;
}
std::string_view sceneUpdateSchema() {
  return kSceneUpdate;
}
std::string_view gridSchema() {
  return kGrid;
}

}  // namespace stride::viz
