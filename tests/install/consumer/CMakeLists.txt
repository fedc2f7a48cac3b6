# A project outside cac that uses its CMake package: the learner (cac::core) on the Bullet
# cart-pole (cac::sim), as a C++ researcher would link them into a simulator of their own.
cmake_minimum_required(VERSION 3.20)
project(cac_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(cac CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cac::core cac::sim)
target_compile_definitions(consumer PRIVATE CAC_PACKAGE_VERSION="${cac_VERSION}")
