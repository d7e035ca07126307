# rmk as a CMake library for firmware builds:
#
#   add_subdirectory(rmk)                      # or FetchContent_MakeAvailable(rmk)
#   target_link_libraries(app PRIVATE rmk::rmk)
#
# Options:
#   RMK_CONFIG_HEADER  path of your own configuration header (see kernel/rmk_config.h);
#                      empty = the defaults (double, 32-bit indices)
#   RMK_PORT           host | cortex-m | riscv | none (none: you provide
#                      rmk_port_cycles() and rmk_port_log() yourself)
# The kernel needs no libc: compile it with your target's flags. Keep
# -ffp-contract=off (added here) so results match the host bit for bit.
cmake_minimum_required(VERSION 3.13)
project(rmk VERSION 0.1.0 LANGUAGES C)

set(RMK_CONFIG_HEADER "" CACHE STRING "rmk configuration header (empty: defaults)")
set(RMK_PORT "none" CACHE STRING "port hooks: host, cortex-m, riscv or none")

file(GLOB RMK_KERNEL_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/kernel/*.c)
set(RMK_SOURCES ${RMK_KERNEL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/arena/rmk_arena.c)
if(RMK_PORT STREQUAL "host")
  list(APPEND RMK_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/port/host/rmk_port_host.c)
elseif(RMK_PORT STREQUAL "cortex-m")
  list(APPEND RMK_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/port/cortex-m/rmk_port_cortexm.c)
elseif(RMK_PORT STREQUAL "riscv")
  list(APPEND RMK_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/port/riscv/rmk_port_riscv.c)
endif()

add_library(rmk STATIC ${RMK_SOURCES})
add_library(rmk::rmk ALIAS rmk)
target_include_directories(rmk PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/kernel
  ${CMAKE_CURRENT_SOURCE_DIR}/arena
  ${CMAKE_CURRENT_SOURCE_DIR}/port
  ${CMAKE_CURRENT_SOURCE_DIR}/config)
set_target_properties(rmk PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(rmk PRIVATE -ffp-contract=off -fno-math-errno
    -Wall -Wextra -Wconversion -Wsign-conversion -Wdouble-promotion -Wcast-align -Wshadow)
  if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
    target_compile_options(rmk PRIVATE -fno-tree-loop-distribute-patterns)
  endif()
  # Users of rmk's headers get the same contraction rule.
  target_compile_options(rmk INTERFACE -ffp-contract=off)
endif()
if(NOT RMK_CONFIG_HEADER STREQUAL "")
  target_compile_definitions(rmk PUBLIC "RMK_CONFIG_HEADER=\"${RMK_CONFIG_HEADER}\"")
endif()
