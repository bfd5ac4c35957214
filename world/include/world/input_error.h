#pragma once
// Bad user input (a scenario, a world file, a map, a log): thrown at the
// boundary with the place it happened, turned into one line and exit code 2
// by tools/. STYLE.md "Three channels for errors".

#include <stdexcept>
#include <string>

namespace world {

// The text with every control character (a line break, a tab, an escape)
// written as \xNN, so a message quoting a file's bytes stays one line.
std::string one_line(const std::string& text);

class InputError : public std::runtime_error {
 public:
  // line is 1-based; 0 when the problem has no line (a missing file).
  // what() is one line: file, key and expectation pass through one_line.
  InputError(std::string file, int line, std::string key, std::string what_expected);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& expected() const { return expected_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string expected_;
};

}  // namespace world
