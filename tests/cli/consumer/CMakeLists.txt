# A project outside Foothold that uses the installed client library.
cmake_minimum_required(VERSION 3.25)
project(foothold_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(foothold 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE foothold::client)
