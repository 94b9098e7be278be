# A C++ project of its own that uses an installed tethersim:
#   cmake -S . -B build && cmake --build build
#   ./build/velocity_tracker /usr/share/tethersim/scenarios/paper/rotate_velocity.yaml --out run.csv
# (with tethersim installed under another prefix, -DCMAKE_PREFIX_PATH=<prefix>).
cmake_minimum_required(VERSION 3.22)
project(tethersim_velocity_tracker LANGUAGES CXX)

find_package(tethersim 0.1 REQUIRED)

add_executable(velocity_tracker velocity_tracker.cpp)
target_link_libraries(velocity_tracker PRIVATE tethersim::tethersim)
