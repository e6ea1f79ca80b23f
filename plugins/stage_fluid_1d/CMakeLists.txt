bedload_add_plugin(stage_fluid_1d SOURCES fluid_1d.cpp ENTRY entry.cpp)
target_link_libraries(stage_fluid_1d_objects PUBLIC bedload::beds)
