// The strict JSON Lines check: every leniency of FlatBuffers' IDL parser (schema statements,
// JSON5-like syntax) is refused with one line naming the column, and every line json_writer
// prints (RFC 8259 plus NaN/Infinity) passes. The independent truth for "is valid JSON" is
// Python's json module where one is at hand; here it is the RFC grammar, case by case.
#include <gtest/gtest.h>

#include "sample_frames.hpp"
#include "stream_buffers.hpp"
#include "stride/io/error.hpp"
#include "stride/io/json_syntax.hpp"
#include "stride/io/json_writer.hpp"

namespace stride {
namespace {

void expectRefused(const std::string& line, const std::string& reason) {
  const auto error = io::strictJsonError(line);
  ASSERT_TRUE(error.has_value()) << "accepted: " << line;
  EXPECT_EQ(error->rfind("invalid JSON at column ", 0), 0u) << *error;
  EXPECT_NE(error->find(reason), std::string::npos) << *error;
  EXPECT_EQ(error->find('\n'), std::string::npos) << *error;
}

TEST(StrictJson, AcceptsEveryLineTheWriterPrints) {
  for (const io::Frame& f : test::sampleFrames()) {
    const std::string line = io::toJson(f.root());
    EXPECT_FALSE(io::strictJsonError(line).has_value()) << *io::strictJsonError(line);
  }
}

TEST(StrictJson, AcceptsTheRfcGrammarAndTheNonFiniteTokens) {
  for (const char* ok : {
           R"({})",
           R"(  {"a" : [ ] , "b":{}}  )",
           "\t{\"a\":1}\r",
           R"({"n":[0,-0,1.5,-2e10,3E+2,4e-3,0.0]})",
           R"({"x":[NaN,Infinity,-Infinity,true,false,null]})",
           R"({"s":"\" \\ \/ \b \f \n \r \t \u00e9 é 🦿"})",
       }) {
    EXPECT_FALSE(io::strictJsonError(ok).has_value()) << ok << ": " << *io::strictJsonError(ok);
  }
}

TEST(StrictJson, RefusesSchemaStatements) {
  expectRefused(R"(include "/dev/stdin";)", "found 'include' (schema statements are not JSON)");
  expectRefused("namespace x;", "found 'namespace'");
  expectRefused(R"(table T { a:int; })", "found 'table'");
  expectRefused(R"(root_type Frame;)", "found 'root_type'");
  expectRefused(R"({"a":1} include "x";)", "column 9: text after the object");
}

TEST(StrictJson, RefusesTheJson5Leniencies) {
  expectRefused(R"({payload_type: "Event"})", "column 2: unquoted key 'payload_type'");
  expectRefused(R"({"code": 'b'})", "column 10: single-quoted string");
  expectRefused(R"({'code': "b"})", "single-quoted string");
  expectRefused(R"({"a":1,})", "column 8: trailing comma before '}'");
  expectRefused(R"({"a":[1,2,]})", "trailing comma before ']'");
  expectRefused(R"({"a":1} // hi)", "column 9: comment after the object");
  expectRefused(R"({"a":/* x */1})", "comment (JSON has no comments)");
  // The issue's line, all of them at once: the first one found is named.
  expectRefused(R"({payload_type: Event, payload: {code: 'b',},} // hi)", "unquoted key");
}

TEST(StrictJson, RefusesNumbersOutsideTheGrammar) {
  expectRefused(R"({"a":0x10})", "hexadecimal number");
  expectRefused(R"({"a":+1})", "expected a value, found '+'");
  expectRefused(R"({"a":.5})", "expected a value, found '.'");
  expectRefused(R"({"a":5.})", "a digit after '.'");
  expectRefused(R"({"a":01})", "leading zero");
  expectRefused(R"({"a":1e})", "a digit in its exponent");
  expectRefused(R"({"a":-})", "a digit after '-'");
  expectRefused(R"({"a":nan})", "unknown word 'nan'");
  expectRefused(R"({"a":inf})", "unknown word 'inf'");
  expectRefused(R"({"a":-inf})", "a digit after '-'");
  expectRefused(R"({"a":1f})", "letters after a number");
}

TEST(StrictJson, RefusesBadStrings) {
  expectRefused("{\"a\":\"x\ty\"}", "control character in a string");
  expectRefused(R"({"a":"\x41"})", "invalid escape '\\x'");
  expectRefused(R"({"a":"\u12"})", "four hex digits");
  expectRefused(R"({"a":"open)", "string not closed");
  expectRefused("{\"a\":\"\xff\"}", "column 7: invalid UTF-8");
}

TEST(StrictJson, RefusesWhatIsNotOneObject) {
  expectRefused("", "empty line");
  expectRefused("[1,2]", "expected a JSON object");
  expectRefused(R"({"a":1}{"b":2})", "text after the object");
  expectRefused(R"({"a":1)", "line ends where ',' or '}' was expected");
  expectRefused(R"({"a" 1})", "expected ':'");
  expectRefused(std::string(io::kMaxJsonDepth, '[').insert(0, "{\"a\":"), "nested deeper than 64");
}

// Through the Reader: each refused line is a one-line FormatError of its frame, after a valid
// first line (which is how the issue found them), and nothing is opened or forwarded.
TEST(StrictJson, ReaderRefusesEachLeniencyAfterAValidLine) {
  const std::string good = R"({"stamp":1,"payload_type":"Event","payload":{"code":"a"}})"
                           "\n";
  for (const char* bad : {
           R"(include "/dev/stdin";)",
           "namespace x;",
           R"({payload_type: Event, payload: {code: 'b',},} // hi)",
           R"({"stamp":1,"payload_type":"Event","payload":{"code":'b'}})",
           R"({"stamp":1,"payload_type":"Event","payload":{"code":"b",}})",
           R"({"stamp":1,"payload_type":"Event","payload":{"code":"b"}} // hi)",
           R"({"stamp":0x1,"payload_type":"Event","payload":{"code":"b"}})",
       }) {
    try {
      test::decode(good + bad + "\n");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const io::FormatError& e) {
      EXPECT_EQ(e.frameIndex(), 1u) << e.what();
      EXPECT_EQ(e.byteOffset(), good.size()) << e.what();
      EXPECT_EQ(e.reason().rfind("invalid JSON at column ", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace stride
