# A firmware-style consumer of rmk through add_subdirectory: `make check`
# configures and builds it, then runs it, to prove the CMake file works.
cmake_minimum_required(VERSION 3.13)
project(rmk_consumer C)
set(RMK_PORT host CACHE STRING "" FORCE)
set(RMK_CONFIG_HEADER rmk_config_f16.h CACHE STRING "" FORCE)
add_subdirectory(../.. rmk)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE rmk::rmk)
