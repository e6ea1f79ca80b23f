bedload_add_plugin(stage_granular_bed SOURCES granular_bed.cpp ENTRY entry.cpp)
target_link_libraries(stage_granular_bed_objects PUBLIC bedload::beds)
