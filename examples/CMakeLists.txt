# Two example problems of a researcher's own, built against an installed ocplab
# (find_package) or beside it (add_subdirectory, which defines the targets first).
cmake_minimum_required(VERSION 3.22)
project(ocplab_examples LANGUAGES CXX)
if(NOT TARGET ocplab::cli)
  find_package(ocplab 0.2 REQUIRED)
endif()

add_executable(examples main.cc)
target_link_libraries(examples PRIVATE ocplab::cli)

add_executable(examples_library_api library_api.cc)
target_link_libraries(examples_library_api PRIVATE ocplab::ocplab)
