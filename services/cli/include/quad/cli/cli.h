// The command-line conventions every quad_* program and quadctl share: --version prints the
// project's version and commit; a usage error (unknown option, bad value, missing argument)
// prints CLI11's message and exits with status 2 (CLI11's own codes, 105, 109, ..., are not
// what the documentation promises); --help and --version exit 0.
//
//   CLI::App app{"..."};
//   quad::cli::add_version(app);
//   ... options ...
//   if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "quad/cli/version.h"

namespace quad::cli {

constexpr int kUsageError = 2;

inline std::string version() { return QUAD_VERSION; }

inline void add_version(CLI::App& app) {
  app.set_version_flag("--version", version(),
                       "print the version (and the commit it was built from) and exit");
}

// Validators for real-valued options. CLI11's Range and PositiveNumber let "nan" through (every
// comparison with it is false) and PositiveNumber lets "inf" through.
inline CLI::Validator range(double lo, double hi) {
  std::ostringstream desc;
  desc << "FLOAT in [" << lo << ", " << hi << "]";
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double x = 0.0;
        if (!CLI::detail::lexical_cast(text, x)) return "'" + text + "' is not a number";
        if (!std::isfinite(x)) return "must be a finite number, got '" + text + "'";
        if (x < lo || x > hi) {
          std::ostringstream m;
          m << "must be in [" << lo << ", " << hi << "], got " << text;
          return m.str();
        }
        return "";
      },
      desc.str());
}

inline CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double x = 0.0;
        if (!CLI::detail::lexical_cast(text, x)) return "'" + text + "' is not a number";
        if (!(std::isfinite(x) && x > 0.0))
          return "must be a finite number > 0, got '" + text + "'";
        return "";
      },
      "POSITIVE");
}

// Parses; returns the exit status to end with, or nothing to go on.
inline std::optional<int> parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kUsageError;
  }
  return std::nullopt;
}

}  // namespace quad::cli
