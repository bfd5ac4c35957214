#include "json_reader.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "world/input_error.h"

namespace run_folder::detail {

const JsonValue* JsonValue::find(const std::string& key) const {
  for (const auto& [k, v] : members)
    if (k == key) return &v;
  return nullptr;
}

namespace {

class Parser {
 public:
  Parser(const std::string& text, const std::string& file) : s_(text), file_(file) {}

  JsonValue document() {
    JsonValue v = value(0);
    space();
    if (i_ < s_.size()) fail("expected the end of the file after the value");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw world::InputError(file_, line_, "", "not valid JSON: " + what); }

  void space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) {
      if (s_[i_] == '\n') ++line_;
      ++i_;
    }
  }

  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(i_, w.size(), w) != 0) return false;
    i_ += w.size();
    return true;
  }

  JsonValue value(int depth) {
    // Deep enough for any run folder file; a limit keeps a hostile file from
    // exhausting the stack.
    if (depth > 64) fail("nested too deeply");
    space();
    if (i_ >= s_.size()) fail("expected a value, got the end of the file");
    JsonValue v;
    v.line = line_;
    const char c = s_[i_];
    if (c == '{') {
      v.kind = JsonValue::Kind::object;
      ++i_;
      space();
      if (i_ < s_.size() && s_[i_] == '}') return ++i_, v;
      for (;;) {
        space();
        if (i_ >= s_.size() || s_[i_] != '"') fail("expected a key in quotes");
        std::string key = string();
        if (v.find(key)) fail("key '" + key + "' appears twice");
        space();
        if (i_ >= s_.size() || s_[i_] != ':') fail("expected ':' after key '" + key + "'");
        ++i_;
        v.members.emplace_back(std::move(key), value(depth + 1));
        space();
        if (i_ < s_.size() && s_[i_] == ',') { ++i_; continue; }
        if (i_ < s_.size() && s_[i_] == '}') return ++i_, v;
        fail("expected ',' or '}'");
      }
    }
    if (c == '[') {
      v.kind = JsonValue::Kind::array;
      ++i_;
      space();
      if (i_ < s_.size() && s_[i_] == ']') return ++i_, v;
      for (;;) {
        v.items.push_back(value(depth + 1));
        space();
        if (i_ < s_.size() && s_[i_] == ',') { ++i_; continue; }
        if (i_ < s_.size() && s_[i_] == ']') return ++i_, v;
        fail("expected ',' or ']'");
      }
    }
    if (c == '"') {
      v.kind = JsonValue::Kind::string;
      v.text = string();
      return v;
    }
    if (literal("null")) return v;
    if (literal("true")) return v.kind = JsonValue::Kind::boolean, v.boolean = true, v;
    if (literal("false")) return v.kind = JsonValue::Kind::boolean, v;
    if (c == '-' || (c >= '0' && c <= '9')) {
      v.kind = JsonValue::Kind::number;
      const std::size_t begin = i_;
      while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '-' || s_[i_] == '+' ||
                                s_[i_] == '.' || s_[i_] == 'e' || s_[i_] == 'E'))
        ++i_;
      v.text = s_.substr(begin, i_ - begin);
      char* end = nullptr;
      std::strtod(v.text.c_str(), &end);
      if (end != v.text.c_str() + v.text.size()) fail("expected a number, got '" + v.text + "'");
      return v;
    }
    fail(std::string("expected a value, got '") + c + "'");
  }

  void hex4(unsigned& code) {
    if (i_ + 4 > s_.size()) fail("expected four hex digits after \\u");
    code = 0;
    for (int k = 0; k < 4; ++k) {
      const char h = s_[i_++];
      code <<= 4;
      if (h >= '0' && h <= '9') code |= static_cast<unsigned>(h - '0');
      else if (h >= 'a' && h <= 'f') code |= static_cast<unsigned>(h - 'a' + 10);
      else if (h >= 'A' && h <= 'F') code |= static_cast<unsigned>(h - 'A' + 10);
      else fail("expected four hex digits after \\u");
    }
  }

  static void append_utf8(std::string& out, unsigned code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  // At the opening quote; returns the characters, the closing quote consumed.
  std::string string() {
    ++i_;
    std::string out;
    for (;;) {
      if (i_ >= s_.size()) fail("expected a closing quote");
      const char c = s_[i_++];
      if (c == '"') return out;
      if (c == '\n') fail("expected a closing quote before the end of the line");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= s_.size()) fail("expected a closing quote");
      const char e = s_[i_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned code = 0;
          hex4(code);
          if (code >= 0xD800 && code < 0xDC00 && s_.compare(i_, 2, "\\u") == 0) {
            i_ += 2;
            unsigned low = 0;
            hex4(low);
            if (low < 0xDC00 || low >= 0xE000) fail("expected the second half of a surrogate pair");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          }
          append_utf8(out, code);
          break;
        }
        default: fail(std::string("unknown escape '\\") + e + "'");
      }
    }
  }

  const std::string& s_;
  const std::string& file_;
  std::size_t i_ = 0;
  int line_ = 1;
};

}  // namespace

JsonValue parse_json(const std::string& text, const std::string& file) { return Parser(text, file).document(); }

JsonValue read_json_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw world::InputError(file, 0, "", "cannot read the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_json(ss.str(), file);
}

void JsonField::fail(const std::string& expected) const {
  throw world::InputError(file_, v_ ? v_->line : line_, key_, expected);
}

JsonField JsonField::operator[](const std::string& member) const {
  const std::string key = key_.empty() ? member : key_ + "." + member;
  if (!v_ || v_->kind != JsonValue::Kind::object) return {nullptr, file_, key, v_ ? v_->line : line_};
  return {v_->find(member), file_, key, v_->line};
}

JsonField JsonField::item(std::size_t k) const {
  const JsonValue& a = array();
  if (k >= a.items.size()) fail("expected an item " + std::to_string(k));
  return {&a.items[k], file_, key_ + "[" + std::to_string(k) + "]", a.line};
}

const JsonValue& JsonField::object() const {
  if (!v_ || v_->kind != JsonValue::Kind::object) fail("expected an object");
  return *v_;
}

const JsonValue& JsonField::array() const {
  if (!v_ || v_->kind != JsonValue::Kind::array) fail("expected an array");
  return *v_;
}

std::string JsonField::string() const {
  if (!v_ || v_->kind != JsonValue::Kind::string) fail("expected a string");
  return v_->text;
}

bool JsonField::boolean() const {
  if (!v_ || v_->kind != JsonValue::Kind::boolean) fail("expected true or false");
  return v_->boolean;
}

std::uint64_t JsonField::whole_number() const {
  if (v_ && v_->kind == JsonValue::Kind::number && !v_->text.empty() &&
      v_->text.find_first_not_of("0123456789") == std::string::npos) {
    errno = 0;
    const unsigned long long n = std::strtoull(v_->text.c_str(), nullptr, 10);
    if (errno == 0) return n;
  }
  fail("expected a whole number");
}

double JsonField::number_or_nan() const { return optional_number().value_or(NAN); }

std::optional<double> JsonField::optional_number() const {
  if (!v_ || v_->kind == JsonValue::Kind::null) return std::nullopt;
  if (v_->kind != JsonValue::Kind::number) fail("expected a number or null");
  return std::strtod(v_->text.c_str(), nullptr);
}

}  // namespace run_folder::detail
