bedload_add_plugin(drag_stokes SOURCES stokes_drag.cpp ENTRY entry.cpp)
