bedload_add_plugin(fluctuation_random_walk SOURCES random_walk.cpp ENTRY entry.cpp)
