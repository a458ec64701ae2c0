# An outside project that uses the installed package (test install_find_package).
cmake_minimum_required(VERSION 3.16)
project(Meshless_subdivision_user LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Meshless_subdivision 0.9 REQUIRED)
add_executable(user user.cpp)
target_link_libraries(user PRIVATE Meshless_subdivision::Meshless_subdivision)
