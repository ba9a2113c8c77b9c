# One application; the mission adds this directory twice (app_a, app_b), named after its
# binary directory.
get_filename_component(app "${CMAKE_CURRENT_BINARY_DIR}" NAME)

if(INTEGRATOR_SUNSAFEPOINT STREQUAL "add_subdirectory")
  add_subdirectory("${SUNSAFEPOINT_SOURCE_DIR}" sunsafepoint)
elseif(INTEGRATOR_SUNSAFEPOINT STREQUAL "find_package")
  find_package(sunsafepoint CONFIG REQUIRED)
else()
  message(FATAL_ERROR "INTEGRATOR_SUNSAFEPOINT is '${INTEGRATOR_SUNSAFEPOINT}'; want add_subdirectory or find_package")
endif()

add_executable(${app} app.c)
target_link_libraries(${app} PRIVATE sunsafepoint::static)
set_target_properties(${app} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(${app} PRIVATE -Wall -Wextra -Werror)
if(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND CMAKE_SYSTEM_PROCESSOR STREQUAL "arm")
  # QEMU's mps2-an386 / mps2-an500: the bare-metal example's start code and memory map; no C
  # library (the library archive's compiler builtins give memcpy and the soft-float routines).
  set(board "${SUNSAFEPOINT_SOURCE_DIR}/examples/bare-metal")
  target_sources(${app} PRIVATE platform_semihosting.c "${board}/startup.c")
  target_link_options(${app} PRIVATE -nostdlib -Wl,--gc-sections "-T${board}/link.ld")
elseif(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  message(FATAL_ERROR "the integrator example has start code for Arm Cortex-M (mps2) only")
else()
  target_sources(${app} PRIVATE platform_hosted.c)
  if(CMAKE_CROSSCOMPILING)
    # One file that runs under user-mode QEMU without the target's loader.
    target_link_options(${app} PRIVATE -static)
  endif()
endif()
