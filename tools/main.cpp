// dsmcl: the command line. Exit codes: 0 success, 2 bad input (one line on
// stderr naming file, line or key), 1 internal error.
//
// The only file that includes CLI11 (slow to compile, DEPENDENCIES.md): it
// turns each tools::Command (command.h) into a sub-command. A command's
// options are written beside its code; a new command adds its factory to
// commands.h and one line to the list below.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <type_traits>
#include <vector>

#include "commands.h"
#include "map_command.h"
#include "world/input_error.h"

namespace {

CLI::App* add_command(CLI::App& app, const tools::Command& command) {
  CLI::App* sub = app.add_subcommand(command.name(), command.help());
  if (!command.example().empty()) sub->footer("Example (from the project's folder):\n  " + command.example());
  for (const tools::Command::Option& o : command.options()) {
    std::visit(
        [&](auto* target) {
          CLI::Option* added = nullptr;
          if constexpr (std::is_same_v<decltype(target), bool*>)
            added = sub->add_flag(o.name, *target, o.help);
          else
            added = sub->add_option(o.name, *target, o.help);
          // CLI11 reads "-1" and 10^23 into a uint64_t as 2^64 - 1, silently:
          // seeds are checked as numbers first (the loader's range, [0, 10^19)).
          if constexpr (std::is_same_v<decltype(target), std::optional<std::uint64_t>*>)
            added->check(CLI::Range(0.0, 9999999999999999999.0));
          if (o.required) added->required();
          if (o.show_default) added->capture_default_str();
        },
        o.target);
  }
  return sub;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dsmcl: Monte Carlo localization with distributed environmental cameras"};
  app.set_version_flag("--version", std::string("dsmcl ") + DSMCL_VERSION);
  app.require_subcommand(0, 1);

  const std::vector<tools::Command> commands = {
      tools::world_command(), tools::run_command(), tools::render_command(), tools::map_command(),
      tools::replay_command(), tools::calibrate_command(), tools::sweep_command(), tools::plot_command(),
  };
  std::vector<CLI::App*> subs;
  for (const tools::Command& c : commands) subs.push_back(add_command(app, c));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version arrive here as "errors" with exit code 0.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "dsmcl: " << world::one_line(e.what()) << " (see dsmcl --help)\n";
    return 2;
  }

  try {
    for (std::size_t i = 0; i < commands.size(); ++i)
      if (app.got_subcommand(subs[i])) return commands[i].run();
    std::cout << app.help();
    return 0;
  } catch (const world::InputError& e) {
    std::cerr << "dsmcl: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dsmcl: internal error: " << world::one_line(e.what()) << "\n";
    return 1;
  }
}
