bedload_add_plugin(contact_hertz_mindlin SOURCES hertz_mindlin.cpp tsuji_damping.cpp ENTRY entry.cpp)
