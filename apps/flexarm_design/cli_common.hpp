// SPDX-License-Identifier: MIT
/// \file
/// \brief What every flexarm_design subcommand shares: argument parsing, the common options
/// (--output, --quiet, --help), atomic output files, and the error-to-exit-code guard.
///
/// A subcommand looks like
///
///   int run_analyze(const std::vector<std::string>& args) {
///     const std::vector<OptionSpec> options = {{"eigenvalues", 0, "N", "how many eigenvalues"}};
///     const Arguments a = parse_arguments("analyze", args, options);
///     if (a.help()) { std::cout << usage("analyze", "SPEC.json [options]", "...", options); return 0; }
///     const ArmSpec spec = load_spec(a.spec_path());
///     ...
///     write_output(a.output(), to_text(envelope("analyze", result)));
///     return 0;
///   }
///
/// Bad input is thrown as flexarm::invalid_argument; main() runs every subcommand inside
/// guarded(), which turns any exception into one line on stderr and exit status 2.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace flexarm::cli {

/// Exit statuses of flexarm_design (see commands.hpp).
enum ExitCode : int {
  exit_success = 0,    ///< ran, and the specification (or certificate) was met
  exit_not_met = 1,    ///< ran and wrote its report, but the specification was not met
  exit_bad_input = 2   ///< bad input or a failure before any report was written
};

/// "flexarm_design"
const char* program_name();
/// The project version ("0.1.0").
const char* version();

/// An option a subcommand accepts.
struct OptionSpec {
  std::string name;        ///< long name without the dashes: "eigenvalues" for --eigenvalues
  char short_name = 0;     ///< one-letter alias ('o' for -o), or 0
  std::string value_name;  ///< "N", "FILE", ... if the option takes a value; empty for a flag
  std::string help;        ///< one line for --help
};

/// The options every subcommand takes, added by parse_arguments and listed by usage():
/// --output/-o FILE (default: standard output), --quiet/-q, --help/-h.
const std::vector<OptionSpec>& common_options();

/// A parsed command line of one subcommand.
class Arguments {
 public:
  Arguments(std::string command, std::vector<std::string> positional, std::map<std::string, std::string> values);

  const std::string& command() const { return command_; }
  const std::vector<std::string>& positional() const { return positional_; }

  /// Whether the flag or option `name` (long name) was given.
  bool has(const std::string& name) const;
  /// The value of option `name`, if given (the last one wins when repeated).
  std::optional<std::string> value(const std::string& name) const;
  /// The value as an integer in [lo, hi], or `fallback` when absent; throws
  /// invalid_argument("--name: ...") for anything else.
  int integer(const std::string& name, int fallback, int lo, int hi) const;
  /// The value as a finite double, or `fallback` when absent.
  double number(const std::string& name, double fallback) const;
  /// The value as text, or `fallback` when absent.
  std::string text(const std::string& name, const std::string& fallback) const;

  bool help() const { return has("help"); }
  bool quiet() const { return has("quiet"); }
  /// --output FILE, or "-" (standard output).
  std::string output() const { return text("output", "-"); }
  /// The one positional argument (the spec file, "-" for standard input); throws a usage error
  /// when there is none or more than one.
  const std::string& spec_path() const;

 private:
  std::string command_;
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;  // flags map to ""
};

/// Parses the arguments after the subcommand name against `options` and common_options().
/// Accepts "--name VALUE", "--name=VALUE", "-n VALUE"; "--" ends the options; a lone "-" is a
/// positional (standard input). Unknown options and missing values throw invalid_argument
/// ("--frobnicate: unknown option (see flexarm_design analyze --help)"). Once --help is seen
/// the rest is not checked.
Arguments parse_arguments(const std::string& command, const std::vector<std::string>& args,
                          const std::vector<OptionSpec>& options);

/// The --help text of a subcommand: a usage line, the summary, and the options (own, then common).
std::string usage(const std::string& command, const std::string& synopsis, const std::string& summary,
                  const std::vector<OptionSpec>& options);

/// Writes `text` to `path`, or to standard output for "-" or "". A file is written atomically:
/// a temporary file in the same directory, flushed to disk, then renamed over `path`; on any
/// failure the temporary is removed, `path` is left as it was, and std::runtime_error names it.
/// A path that exists and is not a regular file (/dev/null, a FIFO, a terminal) is opened and
/// written in place: renaming over it would replace the device with a regular file.
void write_output(const std::string& path, const std::string& text);

/// A progress or summary line on standard error ("flexarm_design: <message>") unless --quiet.
void note(const Arguments& args, const std::string& message);

/// Every report of every command: the shared envelope {"flexarm_version", "command"} followed
/// by the keys of the body, which is `to_json(result)` of what the command computed (its first
/// key names the spec: "spec" for analyze, "name" for design and sizing; docs/spec_schema.md).
/// Call as `envelope("analyze", result)` with <nlohmann/json.hpp> included.
nlohmann::ordered_json envelope(const std::string& command, const nlohmann::ordered_json& body);

/// Pretty JSON text (indent 2, trailing newline). Doubles are written as the shortest decimal
/// that reads back to the same double (at most 17 significant digits); NaN and inf as null.
std::string to_text(const nlohmann::ordered_json& report);
std::string to_text(const nlohmann::json& report);

/// `message` made into one printable line: newlines and other control characters escaped.
std::string one_line(const std::string& message);

/// Prints "flexarm_design: error: <message>" as one line on standard error.
void print_error(const std::string& message);

/// Runs `body` and returns its exit status; any exception becomes print_error(what) and
/// exit_bad_input (flexarm::invalid_argument, other std::exception, and anything else alike).
int guarded(const std::function<int()>& body);

}  // namespace flexarm::cli
