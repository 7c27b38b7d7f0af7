cmake_minimum_required(VERSION 3.25)
project(finner_coast LANGUAGES CXX)

find_package(sixdof 0.2 REQUIRED)

add_executable(finner_coast main.cc)
target_link_libraries(finner_coast PRIVATE sixdof::sixdof)
