bedload_add_plugin(post_predictive_model SOURCES quadrature.cpp mobility_model.cpp predictive_mobility.cpp ENTRY entry.cpp)
