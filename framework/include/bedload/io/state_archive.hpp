// State archive: the named arrays and scalars of a checkpoint, stored in an
// HDF5 group exactly to the bit (doubles as IEEE 754 binary64, integers at
// their own width), so that a restarted run continues bit-identically.
//
// A node or a port's data writes what later steps depend on under its own
// group (`StateWriter::group`); reading names the missing or ill-shaped
// dataset and the checkpoint file (CheckpointError), never crashes.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bedload/core/export.hpp"

namespace bedload {

// A checkpoint that cannot be used: damaged, of another version, of another workflow.
class BEDLOAD_API CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class BEDLOAD_API StateGroup {
 public:
  StateGroup(std::shared_ptr<std::int64_t> handle, std::filesystem::path file, std::string path);
  const std::string& path() const { return path_; }

 protected:
  std::int64_t handle() const { return *handle_; }
  const std::filesystem::path& file() const { return file_; }
  std::string child(const std::string& name) const { return path_ == "/" ? "/" + name : path_ + "/" + name; }

 private:
  std::shared_ptr<std::int64_t> handle_;  // closes the group when the last copy goes
  std::filesystem::path file_;
  std::string path_;
};

class BEDLOAD_API StateWriter : public StateGroup {
 public:
  using StateGroup::StateGroup;
  // The sub-group `name`, created.
  StateWriter group(const std::string& name) const;
  void put(const std::string& name, double value) const;
  void put(const std::string& name, std::int64_t value) const;
  void put(const std::string& name, const std::string& text) const;
  // Supported element types: double, std::int8_t, std::uint8_t, std::int32_t, std::uint32_t, std::int64_t, std::uint64_t.
  template <class T>
  void put(const std::string& name, const std::vector<T>& values) const;
  void put(const std::string& name, const Eigen::Matrix3Xd& values) const;
  // One column of `values` per row of the dataset.
  void put(const std::string& name, const Eigen::MatrixXd& values) const;

 private:
  void putArray(const std::string& name, const void* data, std::int64_t type, std::size_t rows,
                std::size_t columns) const;
};

class BEDLOAD_API StateReader : public StateGroup {
 public:
  using StateGroup::StateGroup;
  StateReader group(const std::string& name) const;
  bool has(const std::string& name) const;
  double getDouble(const std::string& name) const;
  std::int64_t getInt(const std::string& name) const;
  std::string getString(const std::string& name) const;
  template <class T>
  void get(const std::string& name, std::vector<T>& values) const;
  void get(const std::string& name, Eigen::Matrix3Xd& values) const;
  // Reads columns of values.rows() values each (the rows are checked, the columns resized).
  void get(const std::string& name, Eigen::MatrixXd& values) const;
  // Throws CheckpointError naming `what` and the checkpoint when the 1-D array `name`
  // does not hold `expected` values (checked without reading it).
  void expectLength(const std::string& name, const std::string& what, std::size_t expected) const;

 private:
  // Rows of dataset `name`, checked to have `columns` per row (1: a 1-D array).
  std::size_t rowsOf(const std::string& name, std::size_t columns) const;
  void getArray(const std::string& name, void* data, std::int64_t type) const;
  [[noreturn]] void fail(const std::string& message) const;
};

}  // namespace bedload
