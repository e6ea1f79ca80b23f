"""Editing a checkpoint in a test as another build would have written it: the
checksum bedload writes last (/checksum: FNV-1a of every other dataset's path
and bytes, combined in path order; framework/src/io/checkpoint.cpp) computed
again after the edit, so that the file reads as intact."""
import struct

import h5py
import numpy as np

SEED = 1469598103934665603


def fnv(data, seed=SEED):
    h = seed
    for byte in data:
        h = ((h ^ byte) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def rechecksum(file):
    with h5py.File(file, "r+") as h5:
        names = []
        h5.visititems(lambda name, item: names.append(name) if isinstance(item, h5py.Dataset) and name != "checksum"
                      else None)
        combined = SEED
        for name in sorted(names):
            data = np.ascontiguousarray(h5[name][()]).tobytes()
            combined = fnv(struct.pack("<Q", fnv(data, fnv(name.encode()))), combined)
        del h5["checksum"]
        h5["checksum"] = np.array([np.uint64(combined).view(np.int64)])
