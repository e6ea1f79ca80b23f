bedload_add_plugin(stage_settling_sphere SOURCES settling_sphere.cpp ENTRY entry.cpp)
