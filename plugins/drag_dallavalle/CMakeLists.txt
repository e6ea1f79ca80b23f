bedload_add_plugin(drag_dallavalle SOURCES dallavalle_drag.cpp ENTRY entry.cpp)
# The hindrance (1 - phi)^-n through glibc's vector pow (libmvec, within 4 ulp of
# std::pow): GCC calls it from a simd loop only under -ffast-math. A compile
# option only: linked with it, crtfastmath would set flush-to-zero for the whole process.
target_compile_options(drag_dallavalle_objects PRIVATE -ffast-math)
