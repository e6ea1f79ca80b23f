bedload_add_plugin(post_bed_structure SOURCES bed_structure.cpp ENTRY entry.cpp)
