# A project outside clraster that uses the installed package, as a user's
# would: find_package(clraster CONFIG) and link clraster::clraster.
# tests/ci/consumer.sh configures, builds and runs it against a fresh install.
cmake_minimum_required(VERSION 3.20)
project(clraster_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(clraster 0.6 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE clraster::clraster)
