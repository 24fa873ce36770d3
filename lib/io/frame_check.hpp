#pragma once
// The gate every frame passes before any tool reads it: structure (length prefix, file
// identifier, the FlatBuffers Verifier) and then meaning, checked generically by walking the
// embedded reflection schema: format version not newer than ours, a known payload type, every
// float/double finite unless its field (or a field above it) is marked (nonfinite), enum
// values named in their enum, strings valid UTF-8 (so every accepted frame prints as JSON),
// and the array sizes the zero-copy views rely on (map layers of nx * ny cells, terrain heights
// of nx * ny nodes, point clouds of whole xyz triples).
#include <cstdint>
#include <span>
#include <string>

#include "stride/formats/frame_generated.h"

namespace stride::io {

// Checks a size-prefixed frame (prefix included). Returns "" when the frame is good, else the
// reason, naming the offending field by its JSON path (e.g. "payload.joint_position[3]").
std::string checkFrame(std::span<const std::uint8_t> size_prefixed);

// The semantic part alone, on a frame the Verifier has accepted.
std::string checkFrameContents(const fb::Frame& frame);

}  // namespace stride::io
