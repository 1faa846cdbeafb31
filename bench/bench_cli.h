#pragma once
// The benchmarks' command lines, on CLI11 (as the oristudio CLI): the options several benchmarks
// take (--n, --solver) declared once, and a parse that exits 2 with CLI11's message on bad input.
#include <cstdlib>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include "linalg/linear_solver.h"

#include "miura_sheet.h"

namespace oristudio {
namespace bench {

/// --n 5,10,20: the sheet sizes (n x n cells), each an integer >= 1.
inline void add_sizes(CLI::App& app, std::vector<int>* sizes) {
  app.add_option_function<std::string>(
         "--n",
         [sizes](const std::string& text) {
           if (!size_list(text, sizes)) throw CLI::ValidationError("--n", "sizes must be integers >= 1, e.g. 5,10,20");
         },
         "sheet sizes n (n x n cells), comma-separated")
      ->type_name("N,N,...");
}

/// --solver NAME: the linear solver (parse_linear_solver's names).
inline void add_solver(CLI::App& app, LinearSolverKind* kind) {
  app.add_option_function<std::string>(
         "--solver",
         [kind](const std::string& name) {
           if (!parse_linear_solver(name, kind))
             throw CLI::ValidationError("--solver", "one of auto, dense, simplicial, cholmod, mumps");
         },
         "linear solver: auto, dense, simplicial, cholmod or mumps")
      ->type_name("NAME");
}

/// Parses the command line; --help prints the usage and exits 0, bad input exits 2.
inline void parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e) == 0 ? 0 : 2);
  }
}

}  // namespace bench
}  // namespace oristudio
