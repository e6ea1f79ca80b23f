// Whether a run's disk is full: what a failed write is told by, since neither
// HDF5 nor an ofstream says why a write failed. "Full" is less than
// kDiskFullMargin (4 MiB) available to this user on the filesystem holding
// the folder; a write that fails with more free than that is reported as it is.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "bedload/core/export.hpp"

namespace bedload {

inline constexpr std::uintmax_t kDiskFullMargin = std::uintmax_t{4} << 20;

// "the disk holding FOLDER is full (4 kB free of 1.05 MB)", or nothing when it has the margin free.
BEDLOAD_API std::optional<std::string> diskFullReason(const std::filesystem::path& folder);

}  // namespace bedload
