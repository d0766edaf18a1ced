#include "reports/fast_json.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include <fmt/format.h>

namespace biofid::reports {
namespace {

using nlohmann::json;

// Deep enough for any results file; a bound so that hostile input cannot exhaust the stack.
constexpr int kMaxDepth = 256;

class Parser {
 public:
  explicit Parser(std::string_view text)
      : p_(text.data()), begin_(text.data()), end_(text.data() + text.size()) {}

  json ParseDocument() {
    SkipSpace();
    json value = ParseValue(0);
    SkipSpace();
    if (p_ != end_) Fail("unexpected text after the JSON value");
    return value;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw JsonSyntaxError(static_cast<size_t>(p_ - begin_),
                          p_ == end_ ? what + " (the text ends here: truncated?)" : what);
  }

  void SkipSpace() {
    while (p_ != end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
  }

  void Expect(char c) {
    if (p_ == end_ || *p_ != c) Fail(fmt::format("expected '{}'", c));
    ++p_;
  }

  void Literal(std::string_view word) {
    if (static_cast<size_t>(end_ - p_) < word.size() || std::string_view(p_, word.size()) != word) {
      Fail(fmt::format("expected '{}'", word));
    }
    p_ += word.size();
  }

  json ParseValue(int depth) {
    if (depth > kMaxDepth) Fail("nested too deeply");
    if (p_ == end_) Fail("expected a value");
    switch (*p_) {
      case '{':
        return ParseObject(depth);
      case '[':
        return ParseArray(depth);
      case '"':
        return ParseString();
      case 't':
        Literal("true");
        return true;
      case 'f':
        Literal("false");
        return false;
      case 'n':
        Literal("null");
        return nullptr;
      default:
        return ParseNumber();
    }
  }

  json ParseObject(int depth) {
    ++p_;
    json object = json::object();
    SkipSpace();
    if (p_ != end_ && *p_ == '}') {
      ++p_;
      return object;
    }
    for (;;) {
      SkipSpace();
      if (p_ == end_ || *p_ != '"') Fail("expected a key in quotes");
      std::string key = ParseString();
      SkipSpace();
      Expect(':');
      SkipSpace();
      object[std::move(key)] =
          ParseValue(depth + 1);  // a repeated key: the last one wins, as in nlohmann
      SkipSpace();
      if (p_ != end_ && *p_ == ',') {
        ++p_;
        continue;
      }
      Expect('}');
      return object;
    }
  }

  json ParseArray(int depth) {
    ++p_;
    json array = json::array();
    auto& items = array.get_ref<json::array_t&>();
    SkipSpace();
    if (p_ != end_ && *p_ == ']') {
      ++p_;
      return array;
    }
    for (;;) {
      SkipSpace();
      items.push_back(ParseValue(depth + 1));
      SkipSpace();
      if (p_ != end_ && *p_ == ',') {
        ++p_;
        continue;
      }
      Expect(']');
      return array;
    }
  }

  json ParseNumber() {
    // validate the JSON grammar (from_chars alone would accept "+1", "01", ".5", "1.")
    const char* start = p_;
    const char* q = p_;
    bool integer = true;
    if (q != end_ && *q == '-') ++q;
    if (q == end_) Fail("expected a value");
    if (*q == '0') {
      ++q;
    } else if (*q >= '1' && *q <= '9') {
      while (q != end_ && *q >= '0' && *q <= '9') ++q;
    } else {
      Fail("expected a value");
    }
    if (q != end_ && *q == '.') {
      integer = false;
      ++q;
      if (q == end_ || *q < '0' || *q > '9') {
        p_ = q;
        Fail("expected a digit after the decimal point");
      }
      while (q != end_ && *q >= '0' && *q <= '9') ++q;
    }
    if (q != end_ && (*q == 'e' || *q == 'E')) {
      integer = false;
      ++q;
      if (q != end_ && (*q == '+' || *q == '-')) ++q;
      if (q == end_ || *q < '0' || *q > '9') {
        p_ = q;
        Fail("expected a digit in the exponent");
      }
      while (q != end_ && *q >= '0' && *q <= '9') ++q;
    }
    p_ = q;
    if (integer) {
      if (*start == '-') {
        int64_t v = 0;
        if (std::from_chars(start, q, v).ec == std::errc()) return v;
      } else {
        uint64_t v = 0;
        if (std::from_chars(start, q, v).ec == std::errc()) return v;
      }
    }
    double v = 0;
    if (std::from_chars(start, q, v).ec == std::errc::result_out_of_range) {
      // below the smallest subnormal strtod gives 0 (as nlohmann reads it); above the largest, inf
      v = std::strtod(std::string(start, q).c_str(), nullptr);
      if (std::isinf(v)) {
        p_ = start;
        Fail("number out of the range of a double");
      }
    }
    return v;
  }

  static void AppendUtf8(uint32_t cp, std::string* out) {
    if (cp < 0x80) {
      *out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      *out += static_cast<char>(0xC0 | (cp >> 6));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      *out += static_cast<char>(0xE0 | (cp >> 12));
      *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      *out += static_cast<char>(0xF0 | (cp >> 18));
      *out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  uint32_t Hex4() {
    if (end_ - p_ < 4) Fail("expected four hex digits after \\u");
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i, ++p_) {
      const char c = *p_;
      v <<= 4;
      if (c >= '0' && c <= '9')
        v |= static_cast<uint32_t>(c - '0');
      else if (c >= 'a' && c <= 'f')
        v |= static_cast<uint32_t>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F')
        v |= static_cast<uint32_t>(c - 'A' + 10);
      else
        Fail("expected four hex digits after \\u");
    }
    return v;
  }

  std::string ParseString() {
    ++p_;  // the opening quote
    std::string out;
    for (;;) {
      const char* run = p_;
      while (p_ != end_ && *p_ != '"' && *p_ != '\\' && static_cast<unsigned char>(*p_) >= 0x20)
        ++p_;
      out.append(run, p_);
      if (p_ == end_) Fail("unterminated string");
      const char c = *p_;
      if (c == '"') {
        ++p_;
        return out;
      }
      if (c != '\\') Fail("control character in a string (escape it)");
      ++p_;
      if (p_ == end_) Fail("unterminated string");
      switch (*p_++) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          uint32_t cp = Hex4();
          if (cp >= 0xD800 && cp <= 0xDBFF) {  // a surrogate pair
            if (end_ - p_ < 2 || p_[0] != '\\' || p_[1] != 'u')
              Fail("unpaired surrogate in \\u escape");
            p_ += 2;
            const uint32_t low = Hex4();
            if (low < 0xDC00 || low > 0xDFFF) Fail("unpaired surrogate in \\u escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
            Fail("unpaired surrogate in \\u escape");
          }
          AppendUtf8(cp, &out);
          break;
        }
        default:
          --p_;
          Fail("unknown escape in a string");
      }
    }
  }

  const char* p_;
  const char* begin_;
  const char* end_;
};

}  // namespace

JsonSyntaxError::JsonSyntaxError(size_t offset, const std::string& what)
    : std::runtime_error(fmt::format("at byte {}: {}", offset, what)), offset_(offset) {}

nlohmann::json ParseJsonFast(std::string_view text) { return Parser(text).ParseDocument(); }

}  // namespace biofid::reports
