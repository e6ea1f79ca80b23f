// RAII for HDF5 identifiers (private to the framework's io).
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <memory>

namespace bedload::hdf5 {

// Closes `id` with `close`, remembering a failure (see hdf5CloseFailed in output_store.hpp).
herr_t closeRemembering(hid_t id, herr_t (*close)(hid_t));

// Closes an identifier with its own close function; a negative id is left alone.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) closeRemembering(id_, close_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// A group (or file) id shared by the StateWriter / StateReader copies that use it.
inline std::shared_ptr<std::int64_t> sharedId(hid_t id, herr_t (*close)(hid_t)) {
  return {new std::int64_t(id), [close](std::int64_t* held) {
            if (*held >= 0) closeRemembering(*held, close);
            delete held;
          }};
}

inline std::shared_ptr<std::int64_t> sharedGroup(hid_t id) { return sharedId(id, H5Gclose); }

}  // namespace bedload::hdf5
