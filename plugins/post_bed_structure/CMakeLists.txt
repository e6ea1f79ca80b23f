bedload_add_plugin(post_bed_structure SOURCES bed_structure.cpp ENTRY entry.cpp)
target_link_libraries(post_bed_structure_objects PUBLIC bedload::beds)
