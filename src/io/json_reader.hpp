// SPDX-License-Identifier: MIT
/// \file
/// \brief The strict JSON reader behind every spec parser of flexarm::io (private to src/io).
///
/// Each parser (arm specs, sizing specs) reads its schema through these pieces, so that every
/// spec reports problems the same way: "<JSON pointer>: <what was expected>", one line of ASCII.
/// The document is parsed by a SAX handler that knows the pointer of the value being read, so a
/// duplicate key, a number that overflows a double (1e999) or excessive nesting is reported at
/// its field rather than as a character offset.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flexarm/errors.hpp"

namespace flexarm::io_detail {

using nlohmann::json;

/// Throws invalid_argument("<pointer>: <message>").
[[noreturn]] void fail(const std::string& pointer, const std::string& message);

/// The pointer of a member or an element of the value at `pointer` (RFC 6901 escaping).
std::string child(const std::string& pointer, const std::string& key);
std::string child(const std::string& pointer, std::size_t index);

/// Bytes from a broken document as one line of printable ASCII (others become '?').
std::string printable(const std::string& s);

/// Parses `text` strictly (no comments, no duplicate keys, at most `max_nesting` levels);
/// `origin` names the document in messages that have no field to point at.
json parse_document(const std::string& text, const std::string& origin, int max_nesting);

/// The text of a spec file, or of standard input for "-", at most `max_bytes` long. Missing
/// files, directories, special files, unreadable and oversized inputs are rejected naming the
/// path and, in messages, `what` the file should have been ("spec").
std::string read_document(const std::string& path, std::size_t max_bytes, const std::string& what);

/// "number" for any JSON number, else nlohmann's type name ("string", "array", ...).
std::string type_of(const json& j);

/// "got <type>" for messages about a value of the wrong type ("NaN" and "inf" as strings get a
/// hint that JSON has no such numbers).
std::string got(const json& j);

/// Typed access: the value at `pointer` as the type asked for, or a message naming the pointer,
/// what was expected and what was found (`got`).
double as_number(const json& j, const std::string& pointer);
/// An integer in [lo, hi]; integral floats (2.0) are accepted.
long long as_integer(const json& j, const std::string& pointer, long long lo, long long hi);
std::string as_string(const json& j, const std::string& pointer);
bool as_boolean(const json& j, const std::string& pointer);
const json& as_array(const json& j, const std::string& pointer);

/// Physical ranges, checked where the value is read so that the message carries its pointer.
double positive(double v, const std::string& pointer);
double nonnegative(double v, const std::string& pointer);

/// "a, b, c".
std::string join(const std::vector<std::string>& names);

/// A JSON object with a fixed set of allowed keys; "description" (a string) is allowed in every
/// object for human notes and is not listed in messages. Unknown keys are rejected on
/// construction, naming the allowed ones.
class Object {
 public:
  Object(const json& j, std::string pointer, std::vector<std::string> allowed);

  const std::string& pointer() const { return pointer_; }
  std::string at(const std::string& key) const { return child(pointer_, key); }
  const json* find(const std::string& key) const;
  const json& require(const std::string& key) const;

  double number(const std::string& key) const { return as_number(require(key), at(key)); }
  double number_or(const std::string& key, double fallback) const;
  int integer_or(const std::string& key, int fallback, long long lo, long long hi) const;
  std::string string(const std::string& key) const { return as_string(require(key), at(key)); }
  std::string string_or(const std::string& key, const std::string& fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;

 private:
  const json& j_;
  std::string pointer_;
  std::vector<std::string> allowed_;
};

}  // namespace flexarm::io_detail
