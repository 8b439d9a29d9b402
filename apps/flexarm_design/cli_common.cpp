// SPDX-License-Identifier: MIT
/// \file
/// \brief Argument parsing, atomic output and the exception guard of flexarm_design.
#include "cli_common.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "flexarm/errors.hpp"

#ifndef FLEXARM_VERSION
#define FLEXARM_VERSION "unknown"
#endif

namespace flexarm::cli {
namespace {

[[noreturn]] void usage_error(const std::string& command, const std::string& what) {
  throw invalid_argument(what + " (see " + std::string(program_name()) + " " + command + " --help)");
}

const OptionSpec* find_long(const std::vector<OptionSpec>& options, const std::string& name) {
  for (const auto& o : options)
    if (o.name == name) return &o;
  for (const auto& o : common_options())
    if (o.name == name) return &o;
  return nullptr;
}

const OptionSpec* find_short(const std::vector<OptionSpec>& options, char c) {
  for (const auto& o : options)
    if (o.short_name == c) return &o;
  for (const auto& o : common_options())
    if (o.short_name == c) return &o;
  return nullptr;
}

std::string system_error(const std::string& path, const std::string& what, int err) {
  return path + ": " + what + ": " + std::strerror(err);
}

/// write(2) all of `text`, retrying on EINTR and short writes.
bool write_all(int fd, const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

const char* program_name() { return "flexarm_design"; }
const char* version() { return FLEXARM_VERSION; }

const std::vector<OptionSpec>& common_options() {
  static const std::vector<OptionSpec> options = {
      {"output", 'o', "FILE", "write the JSON report to FILE (atomically) instead of standard output"},
      {"quiet", 'q', "", "no progress or summary lines on standard error"},
      {"help", 'h', "", "show this help and exit"},
  };
  return options;
}

Arguments::Arguments(std::string command, std::vector<std::string> positional, std::map<std::string, std::string> values)
    : command_(std::move(command)), positional_(std::move(positional)), values_(std::move(values)) {}

bool Arguments::has(const std::string& name) const { return values_.count(name) != 0; }

std::optional<std::string> Arguments::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

int Arguments::integer(const std::string& name, int fallback, int lo, int hi) const {
  const auto v = value(name);
  if (!v) return fallback;
  const std::string field = "--" + name;
  std::size_t used = 0;
  long long n = 0;
  try {
    n = std::stoll(*v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (v->empty() || used != v->size()) throw invalid_argument(field + ": expected an integer, got '" + one_line(*v) + "'");
  FLEXARM_CHECK(n >= lo, field, "must be at least " << lo);
  FLEXARM_CHECK(n <= hi, field, "must be at most " << hi);
  return static_cast<int>(n);
}

double Arguments::number(const std::string& name, double fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  const std::string field = "--" + name;
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(*v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (v->empty() || used != v->size() || !std::isfinite(x))
    throw invalid_argument(field + ": expected a finite number, got '" + one_line(*v) + "'");
  return x;
}

std::string Arguments::text(const std::string& name, const std::string& fallback) const {
  const auto v = value(name);
  return v ? *v : fallback;
}

const std::string& Arguments::spec_path() const {
  if (positional_.empty()) usage_error(command_, "missing the spec file argument");
  if (positional_.size() > 1)
    usage_error(command_, "expected one spec file, got " + std::to_string(positional_.size()) + " arguments ('" +
                              one_line(positional_[0]) + "', '" + one_line(positional_[1]) + "', ...)");
  return positional_.front();
}

Arguments parse_arguments(const std::string& command, const std::vector<std::string>& args,
                          const std::vector<OptionSpec>& options) {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;
  bool options_ended = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (options_ended || arg == "-" || arg.empty() || arg[0] != '-') {
      positional.push_back(arg);
      continue;
    }
    if (arg == "--") {
      options_ended = true;
      continue;
    }
    const OptionSpec* spec = nullptr;
    std::optional<std::string> inline_value;
    std::string shown;
    if (arg.rfind("--", 0) == 0) {
      const auto eq = arg.find('=');
      const std::string name = arg.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
      if (eq != std::string::npos) inline_value = arg.substr(eq + 1);
      shown = "--" + name;
      spec = find_long(options, name);
    } else {
      shown = arg.substr(0, 2);
      if (arg.size() > 2) inline_value = arg.substr(2);  // -o FILE or -oFILE
      spec = find_short(options, arg[1]);
    }
    if (!spec) usage_error(command, one_line(shown) + ": unknown option");
    if (spec->name == "help") {
      values["help"] = "";
      break;  // the rest is not checked: --help always works
    }
    if (spec->value_name.empty()) {
      if (inline_value) usage_error(command, shown + ": takes no value");
      values[spec->name] = "";
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= args.size()) usage_error(command, shown + ": missing value " + spec->value_name);
      inline_value = args[++i];
    }
    values[spec->name] = *inline_value;
  }
  return Arguments(command, std::move(positional), std::move(values));
}

std::string usage(const std::string& command, const std::string& synopsis, const std::string& summary,
                  const std::vector<OptionSpec>& options) {
  std::ostringstream out;
  out << "usage: " << program_name() << " " << command << " " << synopsis << "\n\n" << summary << "\n\noptions:\n";
  auto list = [&](const std::vector<OptionSpec>& opts) {
    for (const auto& o : opts) {
      std::string left = "  ";
      left += o.short_name ? std::string("-") + o.short_name + ", " : std::string("    ");
      left += "--" + o.name;
      if (!o.value_name.empty()) left += " " + o.value_name;
      out << left;
      if (left.size() < 28)
        out << std::string(28 - left.size(), ' ');
      else
        out << "\n" << std::string(28, ' ');
      out << o.help << "\n";
    }
  };
  list(options);
  list(common_options());
  out << "\nexit status: 0 success, 1 ran but the specification was not met, 2 bad input or error\n";
  return out.str();
}

void write_output(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  if (path.empty() || path == "-") {
    std::cout << text << std::flush;
    if (!std::cout) throw std::runtime_error("standard output: write failed");
    return;
  }
  const fs::path target(path);
  std::error_code status_error;
  const fs::file_status existing = fs::status(target, status_error);  // follows symlinks
  if (!status_error && fs::exists(existing) && !fs::is_regular_file(existing)) {
    if (fs::is_directory(existing)) throw std::runtime_error(path + ": is a directory");
    // a device or a FIFO: write into it (no temporary, no rename, no fsync)
    const int out = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (out < 0) throw std::runtime_error(system_error(path, "cannot open for writing", errno));
    if (!write_all(out, text)) {
      const int err = errno;
      ::close(out);
      throw std::runtime_error(system_error(path, "write failed", err));
    }
    if (::close(out) != 0) throw std::runtime_error(system_error(path, "write failed", errno));
    return;
  }
  static std::atomic<unsigned> counter{0};
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string temp =
      (dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++)))
          .string();
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw std::runtime_error(system_error(path, "cannot create a file in its directory", errno));
  auto give_up = [&](const std::string& what, int err) {
    ::close(fd);
    ::unlink(temp.c_str());
    throw std::runtime_error(system_error(path, what, err));
  };
  if (!write_all(fd, text)) give_up("write failed", errno);
  if (::fsync(fd) != 0) give_up("cannot flush to disk", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    throw std::runtime_error(system_error(path, "write failed", err));
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    throw std::runtime_error(system_error(path, "cannot replace the file", err));
  }
}

void note(const Arguments& args, const std::string& message) {
  if (!args.quiet()) std::cerr << program_name() << ": " << one_line(message) << "\n";
}

nlohmann::ordered_json envelope(const std::string& command, const nlohmann::ordered_json& body) {
  nlohmann::ordered_json report = nlohmann::ordered_json::object();
  report["flexarm_version"] = version();
  report["command"] = command;
  for (auto it = body.begin(); it != body.end(); ++it) report[it.key()] = it.value();
  return report;
}

std::string to_text(const nlohmann::ordered_json& report) { return report.dump(2) + "\n"; }
std::string to_text(const nlohmann::json& report) { return report.dump(2) + "\n"; }

std::string one_line(const std::string& message) {
  std::string out;
  for (unsigned char c : message) {
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += ' ';
    else if (c < 0x20 || c == 0x7f)
      out += '?';
    else
      out += static_cast<char>(c);
  }
  return out;
}

void print_error(const std::string& message) {
  std::cerr << program_name() << ": error: " << one_line(message) << std::endl;
}

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const invalid_argument& e) {
    print_error(e.what());
  } catch (const nlohmann::json::exception& e) {
    print_error(std::string("internal JSON error: ") + e.what());
  } catch (const std::bad_alloc&) {
    print_error("out of memory");
  } catch (const std::exception& e) {
    print_error(e.what());
  } catch (...) {
    print_error("unknown error");
  }
  return exit_bad_input;
}

}  // namespace flexarm::cli
