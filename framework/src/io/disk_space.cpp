#include "bedload/io/disk_space.hpp"

#include <fmt/format.h>

#include <system_error>

namespace bedload {

namespace {

std::string bytesText(std::uintmax_t bytes) {
  const double value = static_cast<double>(bytes);
  if (value >= 1e9) return fmt::format("{:.3g} GB", value / 1e9);
  if (value >= 1e6) return fmt::format("{:.3g} MB", value / 1e6);
  return fmt::format("{:.3g} kB", value / 1e3);
}

}  // namespace

std::optional<std::string> diskFullReason(const std::filesystem::path& folder) {
  std::error_code error;
  const auto space = std::filesystem::space(folder, error);
  if (error || space.available >= kDiskFullMargin) return std::nullopt;
  return fmt::format("the disk holding {} is full ({} free of {})", folder.string(), bytesText(space.available),
                     bytesText(space.capacity));
}

}  // namespace bedload
