find_package(benchmark REQUIRED)
add_executable(world_benchmark world_benchmark.cpp)
target_link_libraries(world_benchmark PRIVATE tethersim_app benchmark::benchmark)
