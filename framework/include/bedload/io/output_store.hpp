// The run's HDF5 file (profiles.h5): `/meta/` (resolved workflow, versions,
// seed, threads), `/series/` time series that grow as the run goes, and
// `/profiles/` datasets. The writes go to FILE.partial; publish() flushes it
// and copies it over FILE atomically (FILE.tmp, renamed), so FILE is always a
// whole file as of the last publish: a run publishes at each checkpoint and at
// its end, and a failure, a kill or a full disk after that leaves it readable.
// A store that never publishes (a restart refused while its state is read)
// leaves FILE as it was. The partial file is removed when the store closes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bedload/core/export.hpp"

namespace bedload {

class BEDLOAD_API OutputStore {
 public:
  explicit OutputStore(const std::filesystem::path& file);  // creates or truncates FILE.partial
  ~OutputStore();
  OutputStore(const OutputStore&) = delete;
  OutputStore& operator=(const OutputStore&) = delete;

  const std::filesystem::path& file() const { return file_; }
  void writeString(const std::string& path, const std::string& text);
  void writeInt(const std::string& path, std::int64_t value);
  void writeDoubles(const std::string& path, const std::vector<double>& values, const std::string& unit = "");
  // Appends to a growing 1-D dataset, creating it on first use.
  void appendDoubles(const std::string& path, const std::vector<double>& values, const std::string& unit = "");
  void flush();
  // Flushes and makes FILE this store's contents; throws std::runtime_error when it cannot.
  void publish();

 private:
  void createParentGroups(const std::string& path);
  void setUnit(std::int64_t dataset, const std::string& unit);

  std::filesystem::path file_, working_;
  std::int64_t handle_ = -1;
  std::map<std::string, std::int64_t> growing_;  // open appendable datasets
};

// Whether an HDF5 file or object of this process failed to close (a full disk
// leaves HDF5 unable to flush it). HDF5 then keeps it open, and its exit
// handler crashes closing it again: a program should end with std::_Exit once
// its own files are closed.
BEDLOAD_API bool hdf5CloseFailed();

// The 1-D double dataset `path` of a finished run's HDF5 file (e.g. /profiles/vx);
// throws std::runtime_error naming the file and the dataset when either is missing.
BEDLOAD_API std::vector<double> readDoubles(const std::filesystem::path& file, const std::string& path);

// The string dataset `path` (e.g. /meta/workflow); throws like readDoubles.
BEDLOAD_API std::string readString(const std::filesystem::path& file, const std::string& path);

// Every 1-D double dataset directly in `group` (e.g. /profiles), in name order, with its unit.
struct NamedValues {
  std::string name, unit;
  std::vector<double> values;
};
BEDLOAD_API std::vector<NamedValues> readGroup(const std::filesystem::path& file, const std::string& group);

}  // namespace bedload
