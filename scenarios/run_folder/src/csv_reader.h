#pragma once
// Reading the run folder's CSV files (metrics.csv, events.csv): records
// with their line numbers, a header's columns by name, numbers with the
// place of a bad one. Internal to run_folder.

#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

namespace run_folder::detail {

class CsvReader {
 public:
  // Opens `path` and reads its header; throws world::InputError naming the
  // file when it cannot be read or has no header line.
  explicit CsvReader(std::string path);

  const std::string& path() const { return path_; }
  const std::vector<std::string>& header() const { return header_; }
  // The index of column `name`; throws world::InputError (line 1, the
  // column) when the header lacks it.
  std::size_t column(const std::string& name) const;
  bool has_column(const std::string& name) const;

  // The next record's fields (a quoted field may span lines) and the line it
  // starts on; empty lines are skipped. False at the end of the file. Throws
  // world::InputError at the record's line when its field count is not the
  // header's, or a quote is never closed.
  bool next(std::vector<std::string>& fields, int& line);

 private:
  bool record(std::vector<std::string>& fields, int& line);
  std::string path_;
  std::ifstream in_;
  int line_ = 0;  // lines read so far
  std::vector<std::string> header_;
};

// A number field; empty (the writers' NaN or infinity) is NaN. Throws
// world::InputError naming file, line and column otherwise.
double csv_number(const std::string& field, const std::string& file, int line, const std::string& column);
// A whole number field (a count). Throws world::InputError as csv_number.
std::size_t csv_count(const std::string& field, const std::string& file, int line, const std::string& column);

}  // namespace run_folder::detail
