// FNV-1a, 64 bits (Fowler, Noll & Vo): the checksum of what the program
// writes and later reads back (checkpoints, cached beds), to tell a damaged
// file from a good one. Not cryptographic: it detects accidents, not tampering.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace bedload {

inline constexpr std::uint64_t kChecksumSeed = 1469598103934665603ull;

// The checksum of `bytes` bytes at `data`, continuing from `hash`.
inline std::uint64_t checksumOf(const void* data, std::size_t bytes, std::uint64_t hash = kChecksumSeed) {
  for (const unsigned char c : std::string_view(static_cast<const char*>(data), bytes)) hash = (hash ^ c) * 1099511628211ull;
  return hash;
}

inline std::uint64_t checksumOf(std::string_view text, std::uint64_t hash = kChecksumSeed) {
  return checksumOf(text.data(), text.size(), hash);
}

}  // namespace bedload
