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

#include <arpa/inet.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "quad/cli/exit_code.h"
#include "quad/cli/version.h"

namespace quad::cli {

inline std::string version() { return QUAD_VERSION; }

inline void add_version(CLI::App& app) {
  app.set_version_flag("--version", version(),
                       "print the version (and the commit it was built from) and exit");
}

// The options every DDS program names alike, defined once: -D/--domain, -q/--qos, -m/--mode,
// -l/--log-level (the help text may say more for a program).
inline const char* kQosHelp =
    "Fast DDS XML QoS profiles (default: quad_qos.xml beside the executable, or "
    "PREFIX/share/quad-dds/quad_qos.xml once installed)";
template <class T>
CLI::Option* add_domain_option(CLI::App& app, T& domain,
                               const std::string& help = "DDS domain id") {
  return app.add_option("-D,--domain", domain, help)
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
}
template <class T>
CLI::Option* add_qos_option(CLI::App& app, T& qos, const std::string& help = kQosHelp) {
  return app.add_option("-q,--qos", qos, help);
}
template <class T>
CLI::Option* add_mode_option(CLI::App& app, T& mode) {
  return app.add_option("-m,--mode", mode, "lockstep or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}))
      ->capture_default_str();
}
// --csv: when the recorder writes each vehicle's CSV (the recorder's rules, csv_at_end).
template <class T>
CLI::Option* add_csv_option(CLI::App& app, T& csv) {
  return app
      .add_option("--csv", csv,
                  "when the vehicle CSVs are written: live (a line as each step is recorded), "
                  "end (from run.mcap once the run ends: less recorder CPU while flying), auto "
                  "(live up to 128 vehicles, end above)")
      ->check(CLI::IsMember({"auto", "live", "end"}))
      ->capture_default_str();
}
template <class T>
CLI::Option* add_log_level_option(
    CLI::App& app, T& level, const std::string& help = "trace, debug, info, warn, error, off") {
  return app.add_option("-l,--log-level", level, help)
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
      ->capture_default_str();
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

// An address to listen on: an IPv4 or IPv6 literal, or "localhost" (checked when the command
// line is read, before anything is made).
inline CLI::Validator ip_address() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        in_addr a4{};
        in6_addr a6{};
        if (text == "localhost" || ::inet_pton(AF_INET, text.c_str(), &a4) == 1 ||
            ::inet_pton(AF_INET6, text.c_str(), &a6) == 1)
          return "";
        return "'" + text + "' is not an IP address (e.g. 127.0.0.1, 0.0.0.0, ::1) or localhost";
      },
      "ADDRESS");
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
    return rc == 0 ? code(Exit::Ok) : code(Exit::BadInput);
  }
  return std::nullopt;
}

}  // namespace quad::cli
