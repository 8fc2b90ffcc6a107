# The smallest project that uses an installed snookie: snookie's package and nothing else.
#   cmake -S examples/minimal -B build/minimal -DCMAKE_PREFIX_PATH=<snookie prefix>
#   cmake --build build/minimal && build/minimal/minimal <prefix>/share/snookie/worlds/tank.yaml
cmake_minimum_required(VERSION 3.25)
project(snookie_minimal LANGUAGES CXX)

find_package(snookie REQUIRED)

add_executable(minimal main.cc)
target_link_libraries(minimal PRIVATE snookie::snookie)
