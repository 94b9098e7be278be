find_package(benchmark REQUIRED)
add_executable(world_benchmark world_benchmark.cpp)
target_link_libraries(world_benchmark PRIVATE tethersim_app benchmark::benchmark)
target_compile_definitions(world_benchmark PRIVATE TETHERSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
