bedload_add_plugin(post_transport_rate SOURCES transport_rate.cpp transient.cpp mean_error.cpp ENTRY entry.cpp)
