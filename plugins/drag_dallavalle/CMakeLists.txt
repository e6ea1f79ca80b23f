bedload_add_plugin(drag_dallavalle SOURCES dallavalle_drag.cpp ENTRY entry.cpp)
