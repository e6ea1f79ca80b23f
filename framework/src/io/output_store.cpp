#include "bedload/io/output_store.hpp"

#include <hdf5.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>

#include "hdf5_handles.hpp"

namespace bedload {

namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}

hid_t checkId(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
  return id;
}

std::string parentOf(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos || slash == 0 ? "/" : path.substr(0, slash);
}

bool exists(hid_t file, const std::string& path) {
  return H5Lexists(file, path.c_str(), H5P_DEFAULT) > 0;
}

}  // namespace

namespace hdf5 {

namespace {
std::atomic<bool> g_close_failed{false};
}  // namespace

herr_t closeRemembering(hid_t id, herr_t (*close)(hid_t)) {
  const herr_t status = close(id);
  if (status < 0) g_close_failed = true;
  return status;
}

}  // namespace hdf5

bool hdf5CloseFailed() { return hdf5::g_close_failed; }

OutputStore::OutputStore(const std::filesystem::path& file) : file_(file), working_(file.string() + ".partial") {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  handle_ = checkId(H5Fcreate(working_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), "create " + working_.string());
}

OutputStore::~OutputStore() {
  for (auto& [path, dataset] : growing_) hdf5::closeRemembering(dataset, H5Dclose);
  if (handle_ >= 0) hdf5::closeRemembering(handle_, H5Fclose);
  std::error_code ignored;
  std::filesystem::remove(working_, ignored);
}

void OutputStore::publish() {
  flush();
  const std::filesystem::path temporary = file_.string() + ".tmp";
  std::error_code error;
  std::filesystem::copy_file(working_, temporary, std::filesystem::copy_options::overwrite_existing, error);
  if (!error) std::filesystem::rename(temporary, file_, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw std::runtime_error("cannot write " + file_.string() + ": " + error.message() + " (the last whole copy stays)");
  }
}

void OutputStore::createParentGroups(const std::string& path) {
  std::string partial;
  const std::string parent = parentOf(path);
  std::size_t start = 1;
  while (start <= parent.size()) {
    const std::size_t end = std::min(parent.find('/', start), parent.size());
    partial += "/" + parent.substr(start, end - start);
    if (partial != "/" && !exists(handle_, partial))
      check(H5Gclose(checkId(H5Gcreate2(handle_, partial.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                             "create group " + partial)),
            "close group");
    start = end + 1;
  }
}

void OutputStore::setUnit(std::int64_t dataset, const std::string& unit) {
  if (unit.empty()) return;
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, unit.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attribute = H5Acreate2(dataset, "unit", type, space, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(attribute, type, unit.data()), "write unit");
  H5Aclose(attribute);
  H5Sclose(space);
  H5Tclose(type);
}

void OutputStore::writeString(const std::string& path, const std::string& text) {
  createParentGroups(path);
  if (exists(handle_, path)) H5Ldelete(handle_, path.c_str(), H5P_DEFAULT);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t dataset =
      checkId(H5Dcreate2(handle_, path.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create " + path);
  const char* data = text.c_str();
  check(H5Dwrite(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &data), "write " + path);
  H5Dclose(dataset);
  H5Sclose(space);
  H5Tclose(type);
}

void OutputStore::writeInt(const std::string& path, std::int64_t value) {
  createParentGroups(path);
  if (exists(handle_, path)) H5Ldelete(handle_, path.c_str(), H5P_DEFAULT);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t dataset = checkId(
      H5Dcreate2(handle_, path.c_str(), H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create " + path);
  check(H5Dwrite(dataset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value), "write " + path);
  H5Dclose(dataset);
  H5Sclose(space);
}

void OutputStore::writeDoubles(const std::string& path, const std::vector<double>& values, const std::string& unit) {
  createParentGroups(path);
  if (exists(handle_, path)) H5Ldelete(handle_, path.c_str(), H5P_DEFAULT);
  const hsize_t size = values.size();
  const hid_t space = H5Screate_simple(1, &size, nullptr);
  const hid_t dataset = checkId(
      H5Dcreate2(handle_, path.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create " + path);
  check(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write " + path);
  setUnit(dataset, unit);
  H5Dclose(dataset);
  H5Sclose(space);
}

void OutputStore::appendDoubles(const std::string& path, const std::vector<double>& values, const std::string& unit) {
  auto it = growing_.find(path);
  if (it == growing_.end()) {
    createParentGroups(path);
    const hsize_t initial = 0, unlimited = H5S_UNLIMITED, chunk = 1024;
    const hid_t space = H5Screate_simple(1, &initial, &unlimited);
    const hid_t properties = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(properties, 1, &chunk);
    const hid_t dataset = checkId(
        H5Dcreate2(handle_, path.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, properties, H5P_DEFAULT), "create " + path);
    H5Pclose(properties);
    H5Sclose(space);
    setUnit(dataset, unit);
    it = growing_.emplace(path, dataset).first;
  }
  if (values.empty()) return;
  const hid_t dataset = it->second;
  const hid_t old_space = H5Dget_space(dataset);
  hsize_t old_size = 0;
  H5Sget_simple_extent_dims(old_space, &old_size, nullptr);
  H5Sclose(old_space);
  const hsize_t count = values.size(), new_size = old_size + count;
  check(H5Dset_extent(dataset, &new_size), "extend " + path);
  const hid_t file_space = H5Dget_space(dataset);
  H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &old_size, nullptr, &count, nullptr);
  const hid_t memory_space = H5Screate_simple(1, &count, nullptr);
  check(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, memory_space, file_space, H5P_DEFAULT, values.data()), "append " + path);
  H5Sclose(memory_space);
  H5Sclose(file_space);
}

void OutputStore::flush() { check(H5Fflush(handle_, H5F_SCOPE_GLOBAL), "flush " + file_.string()); }

namespace {

// An HDF5 file of a finished run, open for reading.
class ReadOnlyFile {
 public:
  explicit ReadOnlyFile(const std::filesystem::path& file) : name_(file.string()) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    handle_ = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (handle_ < 0) throw std::runtime_error("cannot open " + name_ + " (not an HDF5 file of a finished run?)");
  }
  ~ReadOnlyFile() { H5Fclose(handle_); }
  ReadOnlyFile(const ReadOnlyFile&) = delete;
  ReadOnlyFile& operator=(const ReadOnlyFile&) = delete;

  // The open dataset `path`; throws naming the file when it is missing.
  hid_t open(const std::string& path) const {
    if (!exists(handle_, path)) throw std::runtime_error(name_ + " has no dataset " + path);
    return checkId(H5Dopen2(handle_, path.c_str(), H5P_DEFAULT), "open " + path + " of " + name_);
  }
  hid_t handle() const { return handle_; }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  hid_t handle_ = -1;
};

std::vector<double> readDoublesOf(hid_t dataset, const std::string& what) {
  const hid_t space = H5Dget_space(dataset);
  const hssize_t count = H5Sget_simple_extent_npoints(space);
  H5Sclose(space);
  std::vector<double> values(static_cast<std::size_t>(std::max<hssize_t>(count, 0)));
  const herr_t status = H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  check(status, "read " + what);
  return values;
}

std::string unitOf(hid_t dataset) {
  if (H5Aexists(dataset, "unit") <= 0) return "";
  const hid_t attribute = H5Aopen(dataset, "unit", H5P_DEFAULT);
  const hid_t type = H5Aget_type(attribute);
  std::string unit(H5Tget_size(type), '\0');
  H5Aread(attribute, type, unit.data());
  H5Tclose(type);
  H5Aclose(attribute);
  return unit;
}

bool isDoubleVector(hid_t dataset) {
  const hid_t type = H5Dget_type(dataset), space = H5Dget_space(dataset);
  const bool is = H5Tget_class(type) == H5T_FLOAT && H5Sget_simple_extent_ndims(space) == 1;
  H5Sclose(space);
  H5Tclose(type);
  return is;
}

}  // namespace

std::vector<double> readDoubles(const std::filesystem::path& file, const std::string& path) {
  const ReadOnlyFile input(file);
  const hid_t dataset = input.open(path);
  try {
    auto values = readDoublesOf(dataset, path + " of " + input.name());
    H5Dclose(dataset);
    return values;
  } catch (...) {
    H5Dclose(dataset);
    throw;
  }
}

std::string readString(const std::filesystem::path& file, const std::string& path) {
  const ReadOnlyFile input(file);
  const hid_t dataset = input.open(path);
  const hid_t type = H5Dget_type(dataset);
  char* data = nullptr;
  const herr_t status = H5Tis_variable_str(type) > 0
                            ? H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &data)
                            : -1;
  std::string text = status >= 0 && data != nullptr ? data : "";
  if (data != nullptr) H5free_memory(data);
  H5Tclose(type);
  H5Dclose(dataset);
  check(status, "read the string " + path + " of " + input.name());
  return text;
}

std::vector<NamedValues> readGroup(const std::filesystem::path& file, const std::string& group) {
  const ReadOnlyFile input(file);
  if (!exists(input.handle(), group)) throw std::runtime_error(input.name() + " has no group " + group);
  std::vector<std::string> names;
  const auto collect = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  check(H5Literate_by_name(input.handle(), group.c_str(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names,
                           H5P_DEFAULT),
        "list " + group + " of " + input.name());
  std::vector<NamedValues> datasets;
  for (const auto& name : names) {
    const std::string path = group + "/" + name;
    const hid_t dataset = H5Dopen2(input.handle(), path.c_str(), H5P_DEFAULT);
    if (dataset < 0) continue;  // a subgroup
    if (isDoubleVector(dataset)) datasets.push_back({name, unitOf(dataset), readDoublesOf(dataset, path)});
    H5Dclose(dataset);
  }
  return datasets;
}

}  // namespace bedload
