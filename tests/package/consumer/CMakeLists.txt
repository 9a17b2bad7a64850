# A project that is not vkmorph, built against an installed vkmorph package (tests/package/check.sh).
cmake_minimum_required(VERSION 3.25)
project(vkmorph_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(vkmorph 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE vkmorph::vkmorph)
