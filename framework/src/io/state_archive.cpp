#include "bedload/io/state_archive.hpp"

#include <hdf5.h>

#include <array>

#include "hdf5_handles.hpp"

namespace bedload {

namespace {

template <class T>
hid_t nativeType();
template <> hid_t nativeType<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t nativeType<std::int8_t>() { return H5T_NATIVE_INT8; }
template <> hid_t nativeType<std::uint8_t>() { return H5T_NATIVE_UINT8; }
template <> hid_t nativeType<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> hid_t nativeType<std::uint32_t>() { return H5T_NATIVE_UINT32; }
template <> hid_t nativeType<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> hid_t nativeType<std::uint64_t>() { return H5T_NATIVE_UINT64; }

}  // namespace

StateGroup::StateGroup(std::shared_ptr<std::int64_t> handle, std::filesystem::path file, std::string path)
    : handle_(std::move(handle)), file_(std::move(file)), path_(std::move(path)) {}

// --- writing ---

StateWriter StateWriter::group(const std::string& name) const {
  const hid_t id = H5Gcreate2(handle(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (id < 0) throw CheckpointError("cannot create group " + child(name) + " in " + file().string());
  return StateWriter(hdf5::sharedGroup(id), file(), child(name));
}

void StateWriter::putArray(const std::string& name, const void* data, std::int64_t type, std::size_t rows,
                           std::size_t columns) const {
  const std::array<hsize_t, 2> dims{rows, columns};
  const hdf5::Handle space(H5Screate_simple(columns == 1 ? 1 : 2, dims.data(), nullptr), H5Sclose);
  const hdf5::Handle dataset(
      H5Dcreate2(handle(), name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (dataset.get() < 0 || (rows * columns > 0 && H5Dwrite(dataset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0))
    throw CheckpointError("cannot write " + child(name) + " to " + file().string());
}

void StateWriter::put(const std::string& name, double value) const { putArray(name, &value, H5T_NATIVE_DOUBLE, 1, 1); }

void StateWriter::put(const std::string& name, std::int64_t value) const {
  putArray(name, &value, H5T_NATIVE_INT64, 1, 1);
}

void StateWriter::put(const std::string& name, const std::string& text) const {
  putArray(name, text.data(), H5T_NATIVE_CHAR, text.size(), 1);
}

template <class T>
void StateWriter::put(const std::string& name, const std::vector<T>& values) const {
  putArray(name, values.data(), nativeType<T>(), values.size(), 1);
}

void StateWriter::put(const std::string& name, const Eigen::Matrix3Xd& values) const {
  putArray(name, values.data(), H5T_NATIVE_DOUBLE, static_cast<std::size_t>(values.cols()), 3);
}

void StateWriter::put(const std::string& name, const Eigen::MatrixXd& values) const {
  putArray(name, values.data(), H5T_NATIVE_DOUBLE, static_cast<std::size_t>(values.cols()),
           static_cast<std::size_t>(values.rows()));
}

// --- reading ---

StateReader StateReader::group(const std::string& name) const {
  if (!has(name)) fail(child(name) + " is missing");
  const hid_t id = H5Gopen2(handle(), name.c_str(), H5P_DEFAULT);
  if (id < 0) fail(child(name) + " is not a group");
  return StateReader(hdf5::sharedGroup(id), file(), child(name));
}

bool StateReader::has(const std::string& name) const { return H5Lexists(handle(), name.c_str(), H5P_DEFAULT) > 0; }

void StateReader::fail(const std::string& message) const {
  throw CheckpointError("checkpoint " + file().string() + ": " + message);
}

void StateReader::expectLength(const std::string& name, const std::string& what, std::size_t expected) const {
  if (const std::size_t found = rowsOf(name, 1); found != expected)
    fail(path() + " holds " + std::to_string(found) + " " + what + ", this run has " + std::to_string(expected) +
         " (not a checkpoint of this scene)");
}

std::size_t StateReader::rowsOf(const std::string& name, std::size_t columns) const {
  if (!has(name)) fail(child(name) + " is missing");
  const hdf5::Handle dataset(H5Dopen2(handle(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (dataset.get() < 0) fail(child(name) + " is not a dataset");
  const hdf5::Handle space(H5Dget_space(dataset.get()), H5Sclose);
  std::array<hsize_t, 2> dims{0, 1};
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 2) fail(child(name) + " has rank " + std::to_string(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  if ((rank == 1 ? 1 : dims[1]) != columns)
    fail(child(name) + " has " + std::to_string(rank == 1 ? 1 : dims[1]) + " columns, expected " +
         std::to_string(columns));
  return dims[0];
}

void StateReader::getArray(const std::string& name, void* data, std::int64_t type) const {
  const hdf5::Handle dataset(H5Dopen2(handle(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (H5Dread(dataset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) fail("cannot read " + child(name));
}

double StateReader::getDouble(const std::string& name) const {
  if (rowsOf(name, 1) != 1) fail(child(name) + " is not a scalar");
  double value = 0.0;
  getArray(name, &value, H5T_NATIVE_DOUBLE);
  return value;
}

std::int64_t StateReader::getInt(const std::string& name) const {
  if (rowsOf(name, 1) != 1) fail(child(name) + " is not a scalar");
  std::int64_t value = 0;
  getArray(name, &value, H5T_NATIVE_INT64);
  return value;
}

std::string StateReader::getString(const std::string& name) const {
  std::string text(rowsOf(name, 1), '\0');
  if (!text.empty()) getArray(name, text.data(), H5T_NATIVE_CHAR);
  return text;
}

template <class T>
void StateReader::get(const std::string& name, std::vector<T>& values) const {
  values.resize(rowsOf(name, 1));
  if (!values.empty()) getArray(name, values.data(), nativeType<T>());
}

void StateReader::get(const std::string& name, Eigen::Matrix3Xd& values) const {
  values.resize(3, static_cast<Eigen::Index>(rowsOf(name, 3)));
  if (values.cols() > 0) getArray(name, values.data(), H5T_NATIVE_DOUBLE);
}

void StateReader::get(const std::string& name, Eigen::MatrixXd& values) const {
  const Eigen::Index rows = values.rows();
  values.resize(rows, static_cast<Eigen::Index>(rowsOf(name, static_cast<std::size_t>(rows))));
  if (values.size() > 0) getArray(name, values.data(), H5T_NATIVE_DOUBLE);
}

#define BEDLOAD_STATE_ARRAY(T)                                                             \
  template BEDLOAD_API void StateWriter::put(const std::string&, const std::vector<T>&) const; \
  template BEDLOAD_API void StateReader::get(const std::string&, std::vector<T>&) const;
BEDLOAD_STATE_ARRAY(double)
BEDLOAD_STATE_ARRAY(std::int8_t)
BEDLOAD_STATE_ARRAY(std::uint8_t)
BEDLOAD_STATE_ARRAY(std::int32_t)
BEDLOAD_STATE_ARRAY(std::uint32_t)
BEDLOAD_STATE_ARRAY(std::int64_t)
BEDLOAD_STATE_ARRAY(std::uint64_t)
#undef BEDLOAD_STATE_ARRAY

}  // namespace bedload
