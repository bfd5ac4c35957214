#pragma once
// The text of the run folder's files: JSON strings and numbers, CSV fields.

#include <optional>
#include <string>

namespace run_folder {

// The characters of `s` inside a JSON string (quotes and backslashes
// escaped, control characters as \n, \t or \u00XX); no surrounding quotes.
std::string json_escape(const std::string& s);

// A JSON number as the run folder writes it: "%.6f", or null for no value
// or a NaN or infinity.
std::string json_number(const std::optional<double>& v);

// A CSV field: `s` as it is, or quoted (quotes doubled) when it holds a
// comma, a quote or a newline.
std::string csv_field(const std::string& s);

}  // namespace run_folder
