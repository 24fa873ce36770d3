#include "stride/io/json_syntax.hpp"

#include "stride/io/utf8.hpp"

namespace stride::io {

namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
bool isWordChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || isDigit(c) || c == '_';
}
bool isHex(char c) {
  return isDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

// Recursive descent over RFC 8259 §2–§7; recursion is bounded by kMaxJsonDepth.
class Checker {
 public:
  explicit Checker(std::string_view s) : s_(s) {}

  std::optional<std::string> run() {
    if (const auto bad = firstInvalidUtf8(s_)) {
      at_ = *bad;
      return fail("invalid UTF-8");
    }
    skipSpace();
    if (at_ == s_.size()) return fail("empty line");
    if (s_[at_] != '{') {
      if (isWordChar(s_[at_])) {
        return fail("expected a JSON object, found '" + std::string(word()) +
                    "' (schema statements are not JSON)");
      }
      return fail("expected a JSON object ('{')");
    }
    if (!object(1)) return error_;
    skipSpace();
    if (at_ != s_.size()) {
      if (peekComment()) return fail("comment after the object (JSON has no comments)");
      return fail("text after the object (one JSON object per line)");
    }
    return std::nullopt;
  }

 private:
  std::optional<std::string> fail(const std::string& what) {
    if (!error_) error_ = "invalid JSON at column " + std::to_string(at_ + 1) + ": " + what;
    return error_;
  }
  bool bad(const std::string& what) {
    fail(what);
    return false;
  }
  void skipSpace() {
    while (at_ < s_.size() && isSpace(s_[at_])) ++at_;
  }
  bool atEnd() const { return at_ >= s_.size(); }
  char peek() const { return atEnd() ? '\0' : s_[at_]; }
  bool peekComment() const {
    return at_ + 1 < s_.size() && s_[at_] == '/' && (s_[at_ + 1] == '/' || s_[at_ + 1] == '*');
  }
  std::string_view word() const {
    std::size_t end = at_;
    while (end < s_.size() && isWordChar(s_[end]) && end - at_ < 32) ++end;
    return s_.substr(at_, end - at_);
  }
  bool consumeWord(std::string_view w) {
    if (s_.substr(at_, w.size()) != w) return false;
    if (at_ + w.size() < s_.size() && isWordChar(s_[at_ + w.size()])) return false;
    at_ += w.size();
    return true;
  }

  // What is wrong where a value, key or separator was expected.
  bool unexpected(const char* expected) {
    if (atEnd()) return bad(std::string("line ends where ") + expected + " was expected");
    const char c = s_[at_];
    if (peekComment()) return bad("comment (JSON has no comments)");
    if (c == '\'') return bad("single-quoted string (JSON strings use double quotes)");
    return bad(std::string("expected ") + expected + ", found '" + c + "'");
  }

  bool value(int depth) {
    skipSpace();
    const char c = peek();
    if (c == '{') return object(depth + 1);
    if (c == '[') return array(depth + 1);
    if (c == '"') return string();
    if (c == '-' || isDigit(c)) return number();
    if (consumeWord("true") || consumeWord("false") || consumeWord("null") || consumeWord("NaN") ||
        consumeWord("Infinity")) {
      return true;
    }
    if (isWordChar(c)) {
      return bad("unknown word '" + std::string(word()) +
                 "' (values are strings, numbers, NaN, Infinity, true, false, null, objects, "
                 "arrays)");
    }
    return unexpected("a value");
  }

  bool object(int depth) {
    if (depth > kMaxJsonDepth)
      return bad("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    ++at_;  // '{'
    skipSpace();
    if (peek() == '}') {
      ++at_;
      return true;
    }
    for (;;) {
      skipSpace();
      if (peek() != '"') {
        if (peek() == '}') return bad("trailing comma before '}'");
        if (isWordChar(peek()))
          return bad("unquoted key '" + std::string(word()) + "' (keys are double-quoted)");
        return unexpected("a double-quoted key");
      }
      if (!string()) return false;
      skipSpace();
      if (peek() != ':') return unexpected("':'");
      ++at_;
      if (!value(depth)) return false;
      skipSpace();
      if (peek() == ',') {
        ++at_;
        continue;
      }
      if (peek() == '}') {
        ++at_;
        return true;
      }
      return unexpected("',' or '}'");
    }
  }

  bool array(int depth) {
    if (depth > kMaxJsonDepth)
      return bad("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    ++at_;  // '['
    skipSpace();
    if (peek() == ']') {
      ++at_;
      return true;
    }
    for (;;) {
      skipSpace();
      if (peek() == ']') return bad("trailing comma before ']'");
      if (!value(depth)) return false;
      skipSpace();
      if (peek() == ',') {
        ++at_;
        continue;
      }
      if (peek() == ']') {
        ++at_;
        return true;
      }
      return unexpected("',' or ']'");
    }
  }

  bool string() {
    ++at_;  // '"'
    while (!atEnd()) {
      const auto c = static_cast<unsigned char>(s_[at_]);
      if (c == '"') {
        ++at_;
        return true;
      }
      if (c < 0x20) return bad("control character in a string (write it as an escape)");
      if (c != '\\') {
        ++at_;
        continue;
      }
      ++at_;
      const char e = peek();
      if (e == '"' || e == '\\' || e == '/' || e == 'b' || e == 'f' || e == 'n' || e == 'r' ||
          e == 't') {
        ++at_;
        continue;
      }
      if (e == 'u') {
        for (int k = 1; k <= 4; ++k) {
          if (at_ + k >= s_.size() || !isHex(s_[at_ + k])) {
            --at_;
            return bad("\\u needs four hex digits");
          }
        }
        at_ += 5;
        continue;
      }
      --at_;
      return bad(std::string("invalid escape '\\") +
                 (e == '\0' ? std::string() : std::string(1, e)) +
                 "' (JSON has \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX)");
    }
    return bad("string not closed before the end of the line");
  }

  // -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?  or  -Infinity
  bool number() {
    const std::size_t start = at_;
    if (peek() == '-') {
      ++at_;
      if (consumeWord("Infinity")) return true;
    }
    if (!isDigit(peek())) {
      at_ = start;
      return bad("a number needs a digit after '-'");
    }
    if (peek() == '0' && at_ + 1 < s_.size() && isDigit(s_[at_ + 1])) {
      return bad("number with a leading zero");
    }
    if (peek() == '0' && at_ + 1 < s_.size() && (s_[at_ + 1] == 'x' || s_[at_ + 1] == 'X')) {
      return bad("hexadecimal number (JSON numbers are decimal)");
    }
    while (isDigit(peek())) ++at_;
    if (peek() == '.') {
      ++at_;
      if (!isDigit(peek())) return bad("a number needs a digit after '.'");
      while (isDigit(peek())) ++at_;
    }
    if (peek() == 'e' || peek() == 'E') {
      ++at_;
      if (peek() == '+' || peek() == '-') ++at_;
      if (!isDigit(peek())) return bad("a number needs a digit in its exponent");
      while (isDigit(peek())) ++at_;
    }
    if (isWordChar(peek())) return bad("letters after a number");
    return true;
  }

  std::string_view s_;
  std::size_t at_ = 0;
  std::optional<std::string> error_;
};

}  // namespace

std::optional<std::string> strictJsonError(std::string_view line) {
  return Checker(line).run();
}

}  // namespace stride::io
