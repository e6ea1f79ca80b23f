# bedload_bench: DEM throughput on the paper's bed (run through tools/bench_dem).
add_executable(bedload_bench bench_dem.cpp)
target_include_directories(bedload_bench PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(bedload_bench PRIVATE bedload::framework bedload::beds contact_spring_dashpot_objects CLI11::CLI11)
set_target_properties(bedload_bench PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
bedload_set_warnings(bedload_bench)
