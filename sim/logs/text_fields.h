#pragma once
// Splitting a text log line into fields and reading them with checks that
// name the file, line and field (private to sim/logs).

#include <string>
#include <vector>

namespace sim::logs_detail {

// Fields separated by spaces or tabs (a trailing '\r' is dropped).
std::vector<std::string> split_fields(const std::string& line);

class FieldReader {
 public:
  FieldReader(const std::vector<std::string>& fields, const std::string& file, int line)
      : fields_(fields), file_(file), line_(line) {}

  std::size_t size() const { return fields_.size(); }
  // Throws world::InputError keyed by the record name unless lo <= size() <= hi.
  void expect_count_between(std::size_t lo, std::size_t hi, const std::string& layout) const;
  // A finite number at field `index`.
  double finite(std::size_t index, const std::string& what) const;
  // Any number, inf and nan included (laser ranges).
  double number(std::size_t index, const std::string& what) const;
  // A non-negative integer.
  int count(std::size_t index, const std::string& what) const;
  const std::string& text(std::size_t index, const std::string& what) const;
  [[noreturn]] void fail(std::size_t index, const std::string& expected) const;

 private:
  const std::vector<std::string>& fields_;
  const std::string& file_;
  int line_;
};

}  // namespace sim::logs_detail
