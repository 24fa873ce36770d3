#pragma once
// Strict syntax check of one JSON Lines line, run before FlatBuffers' IDL parser sees it.
//
// Why a hand-written checker and not a JSON library: flatbuffers::Parser is what turns a line
// into a frame (it knows the schema, the union, the defaults), but it is a schema-language
// parser that also accepts JSON5-like text (unquoted keys, single quotes, trailing commas,
// comments, hex numbers) and runs schema statements (`include "FILE";` opens files,
// `namespace x;`). A full JSON library in front of it (nlohmann, simdjson, RapidJSON) would
// parse every line a second time into a DOM we then throw away, and none of them accepts
// exactly our extension (the bare tokens NaN, Infinity, -Infinity that json_writer prints).
// The RFC 8259 grammar is small; this is a single pass without allocation, so the strictness
// costs one linear scan per line.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace stride::io {

// Deepest accepted nesting of objects and arrays (frames nest a few levels; FlatBuffers' parser
// stops at 64).
inline constexpr int kMaxJsonDepth = 64;

// nullopt when `line` is exactly one JSON object (RFC 8259: double-quoted keys and strings,
// the standard escapes, numbers without leading '+', leading zeros or hex, true/false/null)
// with optional whitespace around it, where a value may also be NaN, Infinity or -Infinity.
// Otherwise the reason, starting "invalid JSON at column N: " (N counts bytes from 1).
std::optional<std::string> strictJsonError(std::string_view line);

}  // namespace stride::io
