# A program outside the voxface tree that knows only the installed package.
cmake_minimum_required(VERSION 3.16)
project(voxface_consumer LANGUAGES CXX)
find_package(voxface 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE voxface::voxface)
add_executable(train_consumer options.cpp)
target_link_libraries(train_consumer PRIVATE voxface::train)
