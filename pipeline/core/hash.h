#pragma once
/// @file
/// The project's one text hash: 64-bit FNV-1a and its hex spelling (stage keys, cache names,
/// sweep plan hashes and row checksums, a model file's identity). Not a random source
/// (random.h is) and not cryptographic.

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

}  // namespace bifurc
