// iastudio-cli: the command line over the engine. Exit codes: 0 ok, 1 bad input, 2 usage,
// 3 internal failure.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

#include "cli_commands.h"
#include "iastudio/error.h"

namespace {
constexpr int kDeepestBrackets = 16;
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"IA Studio: interval assignment for swept hex meshing", "iastudio-cli"};
  app.require_subcommand(1);
  iastudio::cli::Commands commands(app, argc, argv);
  bool known = argc < 2 || argv[1][0] == '-';
  for (const CLI::App* sub : app.get_subcommands({}))
    if (argc >= 2 && sub->get_name() == argv[1]) known = true;
  if (!known) {
    std::cerr << "error: unknown command '" << argv[1] << "' (run with --help for the commands)\n";
    return 2;
  }
  // CLI11 reads "[a,b]" as a list, one level of recursion per bracket: a value with thousands of
  // nested brackets would overflow the stack inside the parser.
  for (int i = 1; i < argc; ++i) {
    int depth = 0, deepest = 0;
    for (const char* c = argv[i]; *c; ++c)
      deepest = std::max(deepest, depth += *c == '[' ? 1 : (*c == ']' ? -1 : 0));
    if (deepest > kDeepestBrackets) {
      std::cerr << "error: argument " << i << " has brackets nested " << deepest
                << " deep (at most " << kDeepestBrackets << ")\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    return commands.run();
  } catch (const iastudio::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 3;
  }
}
