bedload_add_plugin(stage_binary_collision SOURCES sphere_pair.cpp collision_probe.cpp ENTRY entry.cpp)
