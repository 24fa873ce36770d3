#pragma once
// JSON Schemas of the Foxglove message types `frames mcap` writes (the foxglove.* well-known
// schemas, https://docs.foxglove.dev/docs/visualization/message-schemas), as the text an MCAP
// Schema record carries with encoding "jsonschema". Foxglove picks its panels by the schema
// name; the text describes the fields this toolkit fills.
#include <string_view>

namespace stride::viz {

std::string_view frameTransformsSchema();  // foxglove.FrameTransforms
std::string_view sceneUpdateSchema();      // foxglove.SceneUpdate
std::string_view gridSchema();             // foxglove.Grid

}  // namespace stride::viz
