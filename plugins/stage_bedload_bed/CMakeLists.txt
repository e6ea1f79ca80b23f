bedload_add_plugin(stage_bedload_bed SOURCES bedload_bed.cpp ENTRY entry.cpp)
target_link_libraries(stage_bedload_bed_objects PUBLIC bedload::beds)
