#pragma once
// A small JSON reader for summary.json and timing.json: the whole text into
// a tree whose values know their line, and typed accessors that throw
// world::InputError naming file, line and key path. Internal to run_folder
// (no YAML: a JSON file is read as JSON, its objects in file order).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace run_folder::detail {

struct JsonValue {
  enum class Kind { null, boolean, number, string, array, object };
  Kind kind = Kind::null;
  int line = 0;
  bool boolean = false;
  std::string text;  // a string's characters, a number's digits as written
  std::vector<JsonValue> items;                             // array
  std::vector<std::pair<std::string, JsonValue>> members;  // object, in file order

  const JsonValue* find(const std::string& key) const;
};

// Parses `text` (the contents of `file`, for messages). Throws
// world::InputError(file, line, "", "not valid JSON: ...").
JsonValue parse_json(const std::string& text, const std::string& file);
// Reads and parses `file`; "cannot read the file" when it cannot be opened.
JsonValue read_json_file(const std::string& file);

// Typed views of a value at `key` (a dotted path for messages). Each throws
// world::InputError(file, value's line, key, "expected ...") on a mismatch.
class JsonField {
 public:
  JsonField(const JsonValue* value, std::string file, std::string key, int line_if_absent)
      : v_(value), file_(std::move(file)), key_(std::move(key)), line_(line_if_absent) {}

  bool present() const { return v_ != nullptr; }
  const JsonValue& value() const { return *v_; }
  const std::string& key() const { return key_; }

  // A member of an object (absent: a field that is not present).
  JsonField operator[](const std::string& member) const;
  // The k-th item of an array (key "<key>[k]"); the array must have it.
  JsonField item(std::size_t k) const;
  // Required: absent is an error too.
  const JsonValue& object() const;
  const JsonValue& array() const;
  std::string string() const;
  bool boolean() const;
  std::uint64_t whole_number() const;
  double number_or_nan() const;                   // null: NaN
  std::optional<double> optional_number() const;  // null: nullopt

  [[noreturn]] void fail(const std::string& expected) const;

 private:
  const JsonValue* v_;
  std::string file_, key_;
  int line_;
};

}  // namespace run_folder::detail
