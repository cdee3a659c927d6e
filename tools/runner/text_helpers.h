#pragma once
/// @file
/// Small text helpers the tools share (bifurc::runner and above): the 64-bit FNV-1a hash and
/// its hex spelling (stage keys, cache names, sweep plan hashes and row checksums), CSV cells
/// and single-quoted shell words. Header-only; each used to have copies of its own.

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace bifurc {

/// 64-bit FNV-1a hash of the bytes of `text`, prime 1099511628211, with offset basis
/// 1469598103934665603: one digit short of FNV's 14695981039346656037, kept as it is because
/// stage keys, cache files and sweep checksums on disk are made with it (any fixed basis hashes
/// as well).
inline uint64_t HashText(std::string_view text) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

/// `v` as 16 lower-case hex digits, zero-padded (how a stage key or hash is written).
inline std::string HashHex(uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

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
