#include "json.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace hg::json {

const Value& Value::operator[](std::string_view key) const {
  for (const auto& [name, value] : object())
    if (name == key) return value;
  throw std::out_of_range("JSON object has no key \"" + std::string(key) + "\"");
}

const Value& Value::operator[](size_t index) const {
  return array().at(index);
}

bool Value::contains(std::string_view key) const {
  if (!std::holds_alternative<Object>(data)) return false;
  for (const auto& entry : object())
    if (entry.first == key) return true;
  return false;
}

Value rows(const glm::dmat4& m) {
  Array result;
  for (int i = 0; i < 4; ++i) result.push_back(Array{m[0][i], m[1][i], m[2][i], m[3][i]});
  return result;
}

Value vec(const glm::dvec3& v) {
  return Array{v.x, v.y, v.z};
}
Value vec(const glm::dvec4& v) {
  return Array{v.x, v.y, v.z, v.w};
}

glm::dmat4 to_mat4(const Value& rows) {
  glm::dmat4 m(0.0);
  if (rows.array().size() != 4) throw std::runtime_error("a matrix needs 4 rows");
  for (int i = 0; i < 4; ++i) {
    if (rows[i].array().size() != 4) throw std::runtime_error("a matrix row needs 4 entries");
    for (int j = 0; j < 4; ++j) m[j][i] = rows[i][j].number();
  }
  return m;
}

namespace {

void write_string(std::string& out, const std::string& s) {
  out += '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", c);
      out += escape;
    } else {
      out += c;
    }
  }
  out += '"';
}

// Arrays of numbers stay on one line, so a matrix reads as 4 rows.
bool is_flat(const Array& a) {
  for (const Value& v : a)
    if (!std::holds_alternative<double>(v.data)) return false;
  return true;
}

void write(std::string& out, const Value& value, int indent, int depth) {
  const std::string pad = "\n" + std::string(size_t(indent * (depth + 1)), ' ');
  const std::string end = "\n" + std::string(size_t(indent * depth), ' ');
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::nullptr_t>) {
          out += "null";
        } else if constexpr (std::is_same_v<T, bool>) {
          out += v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, double>) {
          if (!std::isfinite(v)) throw std::domain_error("JSON cannot hold NaN or infinity");
          char text[32];
          const double clean = v == 0.0 ? 0.0 : v;  // no "-0"
          out.append(text, std::to_chars(text, text + sizeof text, clean).ptr);
        } else if constexpr (std::is_same_v<T, std::string>) {
          write_string(out, v);
        } else if constexpr (std::is_same_v<T, Array>) {
          const bool flat = is_flat(v);
          out += '[';
          for (size_t i = 0; i < v.size(); ++i) {
            if (i) out += flat ? ", " : ",";
            if (!flat) out += pad;
            write(out, v[i], indent, depth + 1);
          }
          if (!flat && !v.empty()) out += end;
          out += ']';
        } else {
          out += '{';
          for (size_t i = 0; i < v.size(); ++i) {
            out += i ? "," : "";
            out += pad;
            write_string(out, v[i].first);
            out += ": ";
            write(out, v[i].second, indent, depth + 1);
          }
          if (!v.empty()) out += end;
          out += '}';
        }
      },
      value.data);
}

struct Parser {
  std::string_view text;
  size_t at = 0;

  [[noreturn]] void fail(const char* what) {
    throw std::runtime_error("JSON: " + std::string(what) + " at byte " + std::to_string(at));
  }
  void skip() {
    while (at < text.size() &&
           (text[at] == ' ' || text[at] == '\n' || text[at] == '\t' || text[at] == '\r'))
      ++at;
  }
  bool take(char c) {
    skip();
    if (at < text.size() && text[at] == c) return ++at, true;
    return false;
  }
  void expect(char c) {
    if (!take(c)) fail((std::string("expected '") + c + "'").c_str());
  }
  bool word(std::string_view w) {
    if (text.substr(at, w.size()) != w) return false;
    at += w.size();
    return true;
  }
  // Four hex digits of a \u escape.
  unsigned hex4() {
    if (at + 4 > text.size()) fail("short \\u escape");
    unsigned code = 0;
    const auto [end, error] = std::from_chars(text.data() + at, text.data() + at + 4, code, 16);
    if (error != std::errc() || end != text.data() + at + 4) fail("bad \\u escape");
    at += 4;
    return code;
  }
  static void append_utf8(std::string& out, unsigned code) {
    if (code < 0x80) {
      out += char(code);
    } else if (code < 0x800) {
      out += char(0xC0 | (code >> 6));
      out += char(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += char(0xE0 | (code >> 12));
      out += char(0x80 | ((code >> 6) & 0x3F));
      out += char(0x80 | (code & 0x3F));
    } else {
      out += char(0xF0 | (code >> 18));
      out += char(0x80 | ((code >> 12) & 0x3F));
      out += char(0x80 | ((code >> 6) & 0x3F));
      out += char(0x80 | (code & 0x3F));
    }
  }
  std::string string() {
    expect('"');
    std::string out;
    while (at < text.size() && text[at] != '"') {
      if (text[at] != '\\') {
        out += text[at++];
        continue;
      }
      if (++at >= text.size()) fail("unfinished escape");
      switch (const char c = text[at++]) {
        case '"':
        case '\\':
        case '/': out += c; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned code = hex4();
          if (code >= 0xD800 && code < 0xDC00) {  // a surrogate pair: one code point
            if (!word("\\u")) fail("unpaired surrogate");
            const unsigned low = hex4();
            if (low < 0xDC00 || low >= 0xE000) fail("unpaired surrogate");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          } else if (code >= 0xDC00 && code < 0xE000) {
            fail("unpaired surrogate");
          }
          append_utf8(out, code);
          break;
        }
        default: fail("bad escape");
      }
    }
    if (at >= text.size()) fail("unterminated string");
    ++at;
    return out;
  }
  // The parser recurses once per level: a limit keeps a hostile input off the stack's end.
  static constexpr int max_depth = 256;
  int depth = 0;

  Value value() {
    skip();
    if (at >= text.size()) fail("unexpected end");
    const char c = text[at];
    if ((c == '{' || c == '[') && depth >= max_depth) fail("nested too deeply");
    ++depth;  // undone on every way out, a throw included
    struct Leave {
      int& depth;
      ~Leave() { --depth; }
    } leave{depth};
    if (c == '{') {
      ++at;
      Object o;
      if (take('}')) return o;
      do {
        skip();
        std::string key = string();
        expect(':');
        o.emplace_back(std::move(key), value());
      } while (take(','));
      expect('}');
      return o;
    }
    if (c == '[') {
      ++at;
      Array a;
      if (take(']')) return a;
      do a.push_back(value());
      while (take(','));
      expect(']');
      return a;
    }
    if (c == '"') return string();
    if (word("true")) return true;
    if (word("false")) return false;
    if (word("null")) return Value();
    double number = 0;
    const auto [end, error] =
        std::from_chars(text.data() + at, text.data() + text.size(), number);
    if (error != std::errc() || !std::isfinite(number)) fail("bad value");
    at = size_t(end - text.data());
    return number;
  }
};

}  // namespace

std::string dump(const Value& value, int indent) {
  std::string out;
  write(out, value, indent, 0);
  return out + "\n";
}

Value parse(std::string_view text) {
  Parser parser{text};
  Value result = parser.value();
  parser.skip();
  if (parser.at != text.size()) parser.fail("trailing characters");
  return result;
}

}  // namespace hg::json
