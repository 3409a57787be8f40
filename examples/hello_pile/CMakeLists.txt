# A minimal application that embeds an arches pile in its own b2World, built
# against an installed arches:  cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.20)
project(hello_pile LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(arches 0.1 REQUIRED)
add_executable(hello_pile main.cpp)
# arches_box2d is the embedding alone (it sits beside the engine and reaches only the
# contact law and core); the arch finder and packing fraction this example also
# measures are in arches::arches.
target_link_libraries(hello_pile PRIVATE arches::arches_box2d arches::arches)
