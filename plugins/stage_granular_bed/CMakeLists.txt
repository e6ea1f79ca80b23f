bedload_add_plugin(stage_granular_bed SOURCES granular_bed.cpp ENTRY entry.cpp)
