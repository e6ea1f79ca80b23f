bedload_add_plugin(stage_dem SOURCES dem_stage.cpp ENTRY entry.cpp)
