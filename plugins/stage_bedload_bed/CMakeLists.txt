bedload_add_plugin(stage_bedload_bed SOURCES bedload_bed.cpp ENTRY entry.cpp)
