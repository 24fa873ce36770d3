#pragma once
// JSON Lines input: FlatBuffers' own schema-driven parser (flatbuffers::Parser) on the
// embedded schema text, so a hand-written line is read exactly as flatc would read it
// (NaN/Infinity accepted, unknown fields rejected), after strictJsonError (json_syntax.hpp) has
// let through only RFC 8259 text: the IDL parser alone would also run schema statements and
// accept JSON5-like lines. The parser is heavy to build (it parses the schema), so one
// instance serves a whole stream.
#include <memory>
#include <string>

#include "stride/io/frame.hpp"

namespace flatbuffers {
class Parser;
}

namespace stride::io {

class JsonParser {
 public:
  JsonParser();
  ~JsonParser();
  JsonParser(const JsonParser&) = delete;
  JsonParser& operator=(const JsonParser&) = delete;

  // Parses one line (a single JSON object; no NUL bytes) into a size-prefixed FlatBuffer in
  // out. Returns "" on success, else the reason (e.g. "invalid JSON at column 33: ...").
  std::string parse(const std::string& line, AlignedBytes& out);

 private:
  std::unique_ptr<flatbuffers::Parser> parser_;
};

}  // namespace stride::io
