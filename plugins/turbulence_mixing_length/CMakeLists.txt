bedload_add_plugin(turbulence_mixing_length SOURCES mixing_length.cpp ENTRY entry.cpp)
