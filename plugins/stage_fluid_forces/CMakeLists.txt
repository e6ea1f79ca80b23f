bedload_add_plugin(stage_fluid_forces SOURCES fluid_forces.cpp ENTRY entry.cpp)
