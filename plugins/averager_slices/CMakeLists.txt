bedload_add_plugin(averager_slices SOURCES slice_averager.cpp ENTRY entry.cpp)
