bedload_add_plugin(post_surface_diameter SOURCES surface_diameter.cpp ENTRY entry.cpp)
