#include "csv_reader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "world/input_error.h"

namespace run_folder::detail {

CsvReader::CsvReader(std::string path) : path_(std::move(path)), in_(path_, std::ios::binary) {
  if (!in_) throw world::InputError(path_, 0, "", "cannot read the file");
  int line = 0;
  if (!record(header_, line)) throw world::InputError(path_, 1, "", "expected a header line");
}

std::size_t CsvReader::column(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  if (it == header_.end()) throw world::InputError(path_, 1, name, "expected this column in the header");
  return static_cast<std::size_t>(it - header_.begin());
}

bool CsvReader::has_column(const std::string& name) const {
  return std::find(header_.begin(), header_.end(), name) != header_.end();
}

// One record, split as the writers quote (csv_field): a quote opens and
// closes a quoted part, two quotes inside one are a quote, and a newline
// inside one belongs to the field.
bool CsvReader::record(std::vector<std::string>& fields, int& line) {
  fields.clear();
  std::string text;
  if (!std::getline(in_, text)) return false;
  line = ++line_;
  std::string cur;
  bool quoted = false;
  for (;;) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      const char c = text[i];
      if (quoted) {
        if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') cur += '"', ++i;
        else if (c == '"') quoted = false;
        else cur += c;
      } else if (c == '"') {
        quoted = true;
      } else if (c == ',') {
        fields.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    if (!quoted) break;
    if (!std::getline(in_, text)) throw world::InputError(path_, line, "", "expected a closing quote");
    ++line_;
    cur += '\n';
  }
  fields.push_back(cur);
  return true;
}

bool CsvReader::next(std::vector<std::string>& fields, int& line) {
  do {
    if (!record(fields, line)) return false;
  } while (fields.size() == 1 && fields[0].empty());
  if (fields.size() != header_.size())
    throw world::InputError(path_, line, "", "expected " + std::to_string(header_.size()) + " fields, got " +
                                                 std::to_string(fields.size()));
  return true;
}

double csv_number(const std::string& field, const std::string& file, int line, const std::string& column) {
  if (field.empty()) return std::numeric_limits<double>::quiet_NaN();
  try {
    std::size_t used = 0;
    const double v = std::stod(field, &used);
    if (used == field.size()) return v;
  } catch (const std::logic_error&) {
  }
  throw world::InputError(file, line, column, "expected a number, got '" + field + "'");
}

std::size_t csv_count(const std::string& field, const std::string& file, int line, const std::string& column) {
  const bool digits = !field.empty() && std::all_of(field.begin(), field.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
  if (digits) {
    errno = 0;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(field.c_str(), &end, 10);
    if (errno == 0 && v <= std::numeric_limits<std::size_t>::max()) return static_cast<std::size_t>(v);
  }
  throw world::InputError(file, line, column, "expected a whole number, got '" + field + "'");
}

}  // namespace run_folder::detail
