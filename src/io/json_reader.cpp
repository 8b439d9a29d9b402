// SPDX-License-Identifier: MIT
/// \file
/// \brief The strict JSON reader shared by the spec parsers (json_reader.hpp).
#include "json_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <utility>

namespace flexarm::io_detail {

[[noreturn]] void fail(const std::string& pointer, const std::string& message) {
  throw invalid_argument(pointer + ": " + message);
}

std::string child(const std::string& pointer, const std::string& key) {
  // one reference token (RFC 6901: "~" -> "~0", "/" -> "~1")
  std::string out = pointer + "/";
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}
std::string child(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  return out;
}

namespace {
// ---------------------------------------------------------------------------------------------
// Parsing: a SAX handler that builds the DOM and knows the pointer of the value being read, so
// that a number overflowing to inf (1e999), a duplicate key or excessive nesting is reported at
// its field, not as a bare character offset.

class DomBuilder {
 public:
  explicit DomBuilder(int max_nesting) : max_nesting_(max_nesting) {}
  json root;
  std::string error;  ///< set when the handler itself stops the parse

  bool null() { return put(json(nullptr)); }
  bool boolean(bool v) { return put(json(v)); }
  bool number_integer(json::number_integer_t v) { return put(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return put(json(v)); }
  bool number_float(json::number_float_t v, const json::string_t& /*text*/) { return put(json(v)); }
  bool string(json::string_t& v) { return put(json(std::move(v))); }
  bool binary(json::binary_t& v) { return put(json::binary(std::move(v))); }
  bool start_object(std::size_t /*elements*/) { return open(json::object()); }
  bool start_array(std::size_t /*elements*/) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    json& top = *frames_.back().value;
    if (top.contains(k)) {
      error = child(container_path(), k) + ": duplicate key";
      return false;
    }
    frames_.back().key = k;
    frames_.back().pending = true;
    return true;
  }
  bool parse_error(std::size_t /*position*/, const std::string& /*last_token*/, const nlohmann::detail::exception& ex) {
    parse_failure = ex.what();
    parse_failure_id = ex.id;
    failure_path = path();
    return false;
  }

  std::string parse_failure;
  int parse_failure_id = 0;
  std::string failure_path;

  /// Pointer of the value about to be read (of the member whose key was just read, or of the
  /// next element of the innermost array).
  std::string path() const { return path_to(frames_.size()); }

  /// Pointer of the container being read (the innermost open object or array).
  std::string container_path() const { return frames_.empty() ? std::string() : path_to(frames_.size() - 1); }

 private:
  /// Through the first `depth` frames: an outer array's open child is its last element; in the
  /// innermost frame the next value goes at index size(), or is the member whose key was read.
  std::string path_to(std::size_t depth) const {
    std::string p;
    for (std::size_t i = 0; i < depth; ++i) {
      const auto& f = frames_[i];
      if (f.value->is_object()) {
        if (i + 1 == frames_.size() && !f.pending) break;  // between members: the object itself
        p = child(p, f.key);
      } else {
        p = child(p, f.value->size() - (i + 1 < frames_.size() ? 1 : 0));
      }
    }
    return p;
  }

  struct Frame {
    json* value;
    std::string key;
    bool pending = false;  ///< an object's key was read and its value not yet
  };
  std::vector<Frame> frames_;
  int max_nesting_;

  json* place(json&& v) {
    if (frames_.empty()) {
      root = std::move(v);
      return &root;
    }
    json& top = *frames_.back().value;
    if (top.is_array()) {
      top.push_back(std::move(v));
      return &top.back();
    }
    frames_.back().pending = false;
    json& slot = top[frames_.back().key];
    slot = std::move(v);
    return &slot;
  }
  bool put(json&& v) {
    place(std::move(v));
    return true;
  }
  bool open(json&& container) {
    if (static_cast<int>(frames_.size()) >= max_nesting_) {
      error = (frames_.empty() ? std::string("/") : path()) + ": nested deeper than " +
              std::to_string(max_nesting_) + " levels";
      return false;
    }
    json* p = place(std::move(container));
    frames_.push_back({p, {}, false});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }
};

/// nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 5: ..." without
/// the bracketed id and the "parse error at" prefix.
std::string strip_nlohmann_prefix(std::string what) {
  const auto close = what.find("] ");
  if (what.rfind("[json.exception.", 0) == 0 && close != std::string::npos) what = what.substr(close + 2);
  const std::string prefix = "parse error at ";
  if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
  return printable(what);
}

}  // namespace


json parse_document(const std::string& text, const std::string& origin, int max_nesting) {
  if (std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }))
    fail(origin, "empty document (expected a JSON object)");
  DomBuilder builder(max_nesting);
  const bool ok = json::sax_parse(text, &builder, json::input_format_t::json, /*strict=*/true,
                                  /*ignore_comments=*/false);
  if (ok) return std::move(builder.root);
  if (!builder.error.empty()) throw invalid_argument(builder.error);
  // 406: a number that does not fit a double (1e999): a schema error at its field
  if (builder.parse_failure_id == 406) {
    std::string what = strip_nlohmann_prefix(builder.parse_failure);
    const auto quote = what.find('\'');
    const std::string number = quote == std::string::npos ? std::string() : what.substr(quote);
    fail(builder.failure_path.empty() ? origin : builder.failure_path,
         "number " + number + " is out of the range of a double (must be a finite number)");
  }
  std::string where;
  if (!builder.failure_path.empty()) where = " (in " + builder.failure_path + ")";
  fail(origin, "invalid JSON" + where + ": " + strip_nlohmann_prefix(builder.parse_failure));
}

std::string read_document(const std::string& path, std::size_t max_bytes, const std::string& what) {
  namespace fs = std::filesystem;
  const std::string limit = std::to_string(max_bytes >> 20) + " MiB limit for a " + what;
  std::string text;
  if (path == "-") {
    // read at most one buffer past the limit: a pipe has no size to check first
    std::vector<char> buffer(1 << 16);
    do {
      std::cin.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      text.append(buffer.data(), static_cast<std::size_t>(std::cin.gcount()));
    } while (std::cin && text.size() <= max_bytes);
    if (std::cin.bad()) fail("<stdin>", "read error");
    if (text.size() > max_bytes) fail("<stdin>", "input is larger than the " + limit);
    return text;
  }
  if (path.empty()) fail(what, "no file name given");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) fail(path, "no such file");
  if (fs::is_directory(st)) fail(path, "is a directory, not a " + what + " file");
  if (!fs::is_regular_file(st)) fail(path, "is not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) fail(path, "cannot determine the file size: " + ec.message());
  if (size > max_bytes) fail(path, "is " + std::to_string(size) + " bytes, larger than the " + limit);
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open: ") + std::strerror(errno));
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) fail(path, "read error");
  // the file may have grown between the size check and the read
  if (text.size() > max_bytes) fail(path, "is larger than the " + limit);
  return text;
}

std::string type_of(const json& j) { return j.is_number() ? "number" : j.type_name(); }

namespace {

bool looks_like_nonfinite(const std::string& s) {
  std::string t;
  for (char c : s) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t = t.substr(1);
  return t == "nan" || t == "inf" || t == "infinity";
}

}  // namespace

std::string got(const json& j) {
  if (j.is_string() && looks_like_nonfinite(j.get_ref<const json::string_t&>()))
    return "got string \"" + printable(j.get_ref<const json::string_t&>()) +
           "\" (JSON has no NaN or infinity; give a finite number)";
  return "got " + type_of(j);
}

double as_number(const json& j, const std::string& pointer) {
  if (!j.is_number()) fail(pointer, "expected a number, " + got(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(pointer, "must be a finite number");
  return v;
}

/// An integer in [lo, hi]; integral floats (2.0) are accepted.
long long as_integer(const json& j, const std::string& pointer, long long lo, long long hi) {
  if (!j.is_number()) fail(pointer, "expected an integer, " + got(j));
  long long v = 0;
  if (j.is_number_unsigned()) {
    const auto u = j.get<json::number_unsigned_t>();
    if (u > static_cast<json::number_unsigned_t>(hi)) fail(pointer, "must be at most " + std::to_string(hi));
    v = static_cast<long long>(u);
  } else if (j.is_number_integer()) {
    v = j.get<json::number_integer_t>();
  } else {
    const double d = j.get<double>();
    if (!std::isfinite(d) || d != std::floor(d)) fail(pointer, "expected an integer, got " + j.dump());
    if (d < static_cast<double>(lo)) fail(pointer, "must be at least " + std::to_string(lo));
    if (d > static_cast<double>(hi)) fail(pointer, "must be at most " + std::to_string(hi));
    v = static_cast<long long>(d);
  }
  if (v < lo) fail(pointer, "must be at least " + std::to_string(lo));
  if (v > hi) fail(pointer, "must be at most " + std::to_string(hi));
  return v;
}

std::string as_string(const json& j, const std::string& pointer) {
  if (!j.is_string()) fail(pointer, "expected a string, got " + type_of(j));
  return j.get<std::string>();
}

bool as_boolean(const json& j, const std::string& pointer) {
  if (!j.is_boolean()) fail(pointer, "expected true or false, got " + type_of(j));
  return j.get<bool>();
}

const json& as_array(const json& j, const std::string& pointer) {
  if (!j.is_array()) fail(pointer, "expected an array, got " + type_of(j));
  return j;
}


double positive(double v, const std::string& pointer) {
  if (!(v > 0)) fail(pointer, "must be positive");
  return v;
}

double nonnegative(double v, const std::string& pointer) {
  if (!(v >= 0)) fail(pointer, "must be non-negative");
  return v;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

Object::Object(const json& j, std::string pointer, std::vector<std::string> allowed)
    : j_(j), pointer_(std::move(pointer)), allowed_(std::move(allowed)) {
  if (!j_.is_object()) fail(pointer_.empty() ? "/" : pointer_, "expected an object, got " + type_of(j_));
  for (auto it = j_.begin(); it != j_.end(); ++it) {
    if (it.key() == "description") {
      as_string(it.value(), child(pointer_, it.key()));
      continue;
    }
    if (std::find(allowed_.begin(), allowed_.end(), it.key()) == allowed_.end())
      fail(child(pointer_, it.key()), "unknown field (expected " + join(allowed_) + ")");
  }
}

const json* Object::find(const std::string& key) const {
  const auto it = j_.find(key);
  return it == j_.end() ? nullptr : &*it;
}

const json& Object::require(const std::string& key) const {
  const json* v = find(key);
  if (!v) fail(at(key), "missing field");
  return *v;
}

double Object::number_or(const std::string& key, double fallback) const {
  const json* v = find(key);
  return v ? as_number(*v, at(key)) : fallback;
}

int Object::integer_or(const std::string& key, int fallback, long long lo, long long hi) const {
  const json* v = find(key);
  return v ? static_cast<int>(as_integer(*v, at(key), lo, hi)) : fallback;
}

std::string Object::string_or(const std::string& key, const std::string& fallback) const {
  const json* v = find(key);
  return v ? as_string(*v, at(key)) : fallback;
}

bool Object::boolean_or(const std::string& key, bool fallback) const {
  const json* v = find(key);
  return v ? as_boolean(*v, at(key)) : fallback;
}

}  // namespace flexarm::io_detail
