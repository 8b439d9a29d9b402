// SPDX-License-Identifier: MIT
/// \file
/// \brief Running the flexarm_design executable from a test: its exit status, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace flexarm_test {

/// The whole file, bytes as they are.
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// `s` in single quotes for /bin/sh (a quote inside closes, escapes and reopens).
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct CliRun {
  int status = -1;  ///< the exit status, -1 if the process did not exit normally
  std::string out, err;
};

/// Runs `exe` with `args` (already quoted as needed) and an optional stdin file; stdout and
/// stderr are captured in temporary files, read and removed.
inline CliRun run_cli(const std::string& exe, const std::string& args, const std::string& stdin_file = "") {
  static int counter = 0;
  const std::filesystem::path capture = std::filesystem::temp_directory_path() /
                                        ("flexarm_cli_capture_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string out = capture.string() + ".out", err = capture.string() + ".err";
  std::string cmd = shell_quote(exe) + " " + args + " >" + shell_quote(out) + " 2>" + shell_quote(err);
  if (!stdin_file.empty()) cmd += " <" + shell_quote(stdin_file);
  const int rc = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace flexarm_test
