#pragma once
/// @file
/// Small text helpers the tools share (bifurc::runner and above): CSV cells and single-quoted
/// shell words, and (from pipeline/core/hash.h) the text hash of stage keys and cache names.
/// Header-only; each used to have copies of its own.

#include <string>

#include "pipeline/core/hash.h"

namespace bifurc {

/// `s` as one CSV cell (RFC 4180): unchanged unless it holds a comma, a double quote or a
/// newline; then in double quotes with each double quote doubled.
inline std::string CsvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// `s` as one word of a POSIX shell command: in single quotes, each single quote as '\''.
inline std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace bifurc
