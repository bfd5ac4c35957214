#pragma once
// A dsmcl sub-command as plain data: its name, its help line, its options
// bound to the fields of the command's own options struct, and what to run.
// Each command builds its Command beside its code (run_command.cpp, ...);
// main.cpp, the one file that includes CLI11 (about 10 s to compile,
// DEPENDENCIES.md), turns each into a CLI11 sub-command. No CLI11 here, so a
// command file compiles in the time of its own code.
//
//   Command calibrate_command() {
//     auto o = std::make_shared<CalibrateCommandOptions>();
//     Command c("calibrate", "One line of help", [o] { return run_calibrate_command(*o); });
//     c.option("scenario", o->scenario, "Scenario YAML").required();  // no dashes: positional
//     c.option("--out", o->out_dir, "Output folder");
//     c.flag("--overwrite", o->overwrite, "Replace an existing folder");
//     return c;
//   }

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace tools {

class Command {
 public:
  // The field an option writes (CLI11 converts and checks the text); a
  // bool* is a flag, set when given.
  using Target =
      std::variant<std::string*, double*, int*, std::optional<std::uint64_t>*, std::vector<std::string>*, bool*>;
  struct Option {
    std::string name;  // "--out", or "scenario" for a positional argument
    std::string help;
    Target target;
    bool required = false;
    bool show_default = false;  // print the field's initial value in --help
  };

  // `run` returns the exit code and may throw world::InputError (main.cpp
  // turns it into one line and exit code 2). It owns the options struct the
  // targets point into (capture a shared_ptr to it).
  Command(std::string name, std::string help, std::function<int()> run)
      : name_(std::move(name)), help_(std::move(help)), run_(std::move(run)) {}

  template <typename T>
  Command& option(std::string name, T& target, std::string help) {
    options_.push_back(Option{std::move(name), std::move(help), Target(&target)});
    return *this;
  }
  Command& flag(std::string name, bool& target, std::string help) { return option(std::move(name), target, std::move(help)); }
  // Modify the option added last.
  Command& required() {
    options_.back().required = true;
    return *this;
  }
  Command& show_default() {
    options_.back().show_default = true;
    return *this;
  }
  // One command line that works as written from the project's folder
  // (with ../shared beside it), shown at the end of --help and run by
  // tests/tools/help_examples_test.sh.
  Command& example(std::string line) {
    example_ = std::move(line);
    return *this;
  }
  const std::string& example() const { return example_; }

  const std::string& name() const { return name_; }
  const std::string& help() const { return help_; }
  const std::vector<Option>& options() const { return options_; }  // in --help order
  int run() const { return run_(); }

 private:
  std::string name_;
  std::string help_;
  std::function<int()> run_;
  std::vector<Option> options_;
  std::string example_;
};

}  // namespace tools
