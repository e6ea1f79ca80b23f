bedload_add_plugin(stage_fluid_1d SOURCES fluid_1d.cpp ENTRY entry.cpp)
