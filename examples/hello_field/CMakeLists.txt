# The fast path from a game's side (GrainField in a world of metres: sleeping
# grains, a pile saved and loaded, a crate dropped on it), built against an
# installed arches:  cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.20)
project(hello_field LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(arches 0.1 REQUIRED)
add_executable(hello_field main.cpp)
target_link_libraries(hello_field PRIVATE arches::arches_box2d)
