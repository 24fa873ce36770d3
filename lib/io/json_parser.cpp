#include "stride/io/json_parser.hpp"

#include <cstring>
#include <stdexcept>

#include <flatbuffers/idl.h>

#include "stride/io/json_syntax.hpp"
#include "stride/io/schema.hpp"

namespace stride::io {

namespace {

// The string value following `"payload_type"` in a JSON line, if it is a plain string.
std::string payloadTypeText(const std::string& line) {
  const auto key = line.find("\"payload_type\"");
  if (key == std::string::npos) return {};
  auto p = line.find_first_not_of(" \t:", key + 14);
  if (p == std::string::npos || line[p] != '"') return {};
  const auto end = line.find('"', p + 1);
  if (end == std::string::npos) return {};
  return line.substr(p + 1, end - p - 1);
}

// "1: 33: error: unknown field: bad\n" -> "invalid JSON at column 33: unknown field: bad".
std::string describe(std::string message, const std::string& line) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  for (char& c : message) {
    if (c == '\n') c = ' ';
  }
  std::string column;
  std::string what = message;
  const auto err = message.find("error: ");
  if (err != std::string::npos) {
    what = message.substr(err + 7);
    const auto colon = message.find(": ");
    if (colon != std::string::npos && colon < err) {
      column = message.substr(colon + 2, message.find(':', colon + 2) - colon - 2);
    }
  }
  const std::string type = payloadTypeText(line);
  if (!type.empty() && type != "NONE" && !payloadFromName(type) &&
      what.find("unknown enum value") != std::string::npos) {
    return "unknown payload_type \"" + type + "\" (known: " + payloadNameList() + ")";
  }
  return "invalid JSON" + (column.empty() ? std::string() : " at column " + column) + ": " + what;
}

}  // namespace

JsonParser::JsonParser() {
  flatbuffers::IDLOptions options;
  options.size_prefixed = true;  // the builder's output is exactly a binary stream frame
  parser_ = std::make_unique<flatbuffers::Parser>(options);
  if (!parser_->Parse(schemaText().data())) {
    throw std::logic_error("embedded schema does not parse: " + parser_->error_);
  }
}

JsonParser::~JsonParser() = default;

std::string JsonParser::parse(const std::string& line, AlignedBytes& out) {
  // Parser reads a C string: a NUL would silently end the input early.
  if (const auto nul = line.find('\0'); nul != std::string::npos) {
    return "NUL byte at column " + std::to_string(nul + 1) + " of a JSON line";
  }
  // The IDL parser also reads schema statements and JSON5-like text: only strict JSON reaches it.
  if (auto error = strictJsonError(line)) return std::move(*error);
  if (!parser_->Parse(line.c_str())) return describe(parser_->error_, line);
  out.assign(parser_->builder_.GetBufferPointer(), parser_->builder_.GetSize());
  return {};
}

}  // namespace stride::io
