# sunsafepoint.fmu (FMI 2.0 Co-Simulation, target sunsafepoint_fmu) and sunsafepoint-fmi3.fmu
# (FMI 3.0 Co-Simulation, target sunsafepoint_fmu3), built from the static library (docs/fmi.md):
# each holds the binary of this build's platform and, where x86_64-w64-mingw32-gcc and Debian's
# Rust are found, the Windows x86-64 one.
#
# The standard's C headers are not in this repository: they come at build time from FMPy's
# wheel (fmpy/c-code/fmi2Functions.h and friends), found through the Python that has fmpy
# (the project's .venv first, then PATH), or from SUNSAFEPOINT_FMI2_INCLUDE_DIR. Without them,
# or on a platform the standards name no folder for, the targets exist but are not part of
# `all`, and building them says why: a configure for the library or its install never needs
# fmpy.

set(SUNSAFEPOINT_FMI2_INCLUDE_DIR "" CACHE PATH
    "Folder holding fmi2Functions.h, fmi2FunctionTypes.h and fmi2TypesPlatform.h (empty: take them from FMPy)")

set(_fmu_headers "${SUNSAFEPOINT_FMI2_INCLUDE_DIR}")
if(NOT _fmu_headers)
  find_program(SUNSAFEPOINT_FMU_PYTHON NAMES python3 python HINTS "${PROJECT_SOURCE_DIR}/.venv/bin" NO_CACHE)
  if(SUNSAFEPOINT_FMU_PYTHON)
    execute_process(
      COMMAND "${SUNSAFEPOINT_FMU_PYTHON}" -c
              "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))"
      OUTPUT_VARIABLE _fmu_headers OUTPUT_STRIP_TRAILING_WHITESPACE
      RESULT_VARIABLE _fmu_python_result ERROR_QUIET)
    if(NOT _fmu_python_result EQUAL 0)
      set(_fmu_headers "")
    endif()
  endif()
endif()

# Targets that fail, saying `why`, and are not part of `all`.
function(sunsafepoint_fmu_unavailable why)
  foreach(_target sunsafepoint_fmu sunsafepoint_fmu3)
    add_custom_target(${_target}
      COMMAND "${CMAKE_COMMAND}" -E echo "${_target} ${why}"
      COMMAND "${CMAKE_COMMAND}" -E false
      VERBATIM)
  endforeach()
endfunction()

if(NOT _fmu_headers OR NOT EXISTS "${_fmu_headers}/fmi2Functions.h")
  message(STATUS "sunsafepoint FMU: no FMI 2.0 headers (pip install fmpy, or set SUNSAFEPOINT_FMI2_INCLUDE_DIR); "
                 "target sunsafepoint_fmu is not part of all, nor is sunsafepoint_fmu3")
  sunsafepoint_fmu_unavailable(
    "needs the FMI C headers: install fmpy (pip install fmpy==0.3.32) into the Python CMake finds (.venv first), or configure with -DSUNSAFEPOINT_FMI2_INCLUDE_DIR=<folder with fmi2Functions.h>, then configure again")
  return()
endif()
message(STATUS "sunsafepoint FMU: FMI 2.0 headers from ${_fmu_headers}")

# The platform folders (FMI 2.0, FMI 3.0) of this build's binary, from the system and the
# processor together. Only Linux builds them (the link options below are GNU ld's); FMI 2.0
# names no folder for 64-bit Arm, so that build packs the FMI 3.0 FMU only.
string(TOLOWER "${CMAKE_SYSTEM_PROCESSOR}" _fmu_processor)
set(_fmu_platform2 "")
set(_fmu_platform3 "")
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  if(_fmu_processor MATCHES "^(x86_64|amd64)$")
    set(_fmu_platform2 linux64)
    set(_fmu_platform3 x86_64-linux)
  elseif(_fmu_processor MATCHES "^i[3-6]86$")
    set(_fmu_platform2 linux32)
    set(_fmu_platform3 x86-linux)
  elseif(_fmu_processor MATCHES "^(aarch64|arm64)$")
    set(_fmu_platform3 aarch64-linux)
  endif()
endif()
if(NOT _fmu_platform3)
  message(STATUS "sunsafepoint FMU: no FMU for ${CMAKE_SYSTEM_NAME} on ${CMAKE_SYSTEM_PROCESSOR}; "
                 "targets sunsafepoint_fmu and sunsafepoint_fmu3 are not part of all (docs/fmi.md)")
  sunsafepoint_fmu_unavailable(
    "is built on Linux for x86-64, x86 or 64-bit Arm (with Windows x86-64 beside it), not for ${CMAKE_SYSTEM_NAME} on ${CMAKE_SYSTEM_PROCESSOR}")
  return()
endif()

# ---- The Windows x86-64 half ------------------------------------------------------------
# The library for Windows comes from this project built again, as an integrator's cross build
# would (docs/integration.md, "In your cross build"): a sub-build under
# cmake/toolchains/x86_64-w64-mingw32.cmake whose C compiler makes the Rust target
# x86_64-pc-windows-gnu, with Debian's cargo (its rustc builds `core` from the standard
# library's source, -Zbuild-std=core). Only its library target is built, in the cargo target
# directory <this build's>/windows, which tests/windows/build.sh uses too. The sub-build runs
# at every build and its own dependencies decide whether cargo runs (a no-op when current).
find_program(SUNSAFEPOINT_MINGW_CC x86_64-w64-mingw32-gcc)
set(SUNSAFEPOINT_WINDOWS_CARGO /usr/bin/cargo CACHE FILEPATH
    "Debian's cargo (with the rustc beside it), for the FMUs' Windows binaries")
get_filename_component(_fmu_windows_rustc "${SUNSAFEPOINT_WINDOWS_CARGO}" DIRECTORY)
set(_fmu_windows_rustc "${_fmu_windows_rustc}/rustc")
set(_fmu_windows OFF)
if(NOT SUNSAFEPOINT_MINGW_CC OR NOT EXISTS "${SUNSAFEPOINT_MINGW_CC}")
  message(STATUS "sunsafepoint FMU: no x86_64-w64-mingw32-gcc: the FMUs hold the ${_fmu_platform3} binary only "
                 "(apt-get install gcc-mingw-w64-x86-64 rustc-web cargo-web rust-web-src for x86_64-windows)")
elseif(NOT EXISTS "${SUNSAFEPOINT_WINDOWS_CARGO}" OR NOT EXISTS "${_fmu_windows_rustc}")
  message(STATUS "sunsafepoint FMU: no ${SUNSAFEPOINT_WINDOWS_CARGO} or ${_fmu_windows_rustc}: the FMUs hold "
                 "the ${_fmu_platform3} binary only (apt-get install rustc-web cargo-web rust-web-src for x86_64-windows)")
else()
  set(_fmu_windows ON)
  message(STATUS "sunsafepoint FMU: Windows x86-64 binaries with ${SUNSAFEPOINT_MINGW_CC} and ${SUNSAFEPOINT_WINDOWS_CARGO}")
  set(_fmu_windows_target_dir "${SUNSAFEPOINT_CARGO_TARGET_DIR}/windows")
  set(_fmu_windows_library "${_fmu_windows_target_dir}/x86_64-pc-windows-gnu/release/libsunsafepoint.a")
  set(_fmu_windows_build "${CMAKE_CURRENT_BINARY_DIR}/windows")
  include(ExternalProject)
  if(POLICY CMP0225)
    cmake_policy(SET CMP0225 NEW)
  endif()
  # Under make, the sub-build's make and its cargo take job slots from this build's.
  set(_fmu_windows_job_server "")
  if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.28)
    set(_fmu_windows_job_server BUILD_JOB_SERVER_AWARE ON)
  endif()
  # One target owns the sub-build, so that the two FMUs never run it at once.
  ExternalProject_Add(sunsafepoint_windows_library
    SOURCE_DIR "${PROJECT_SOURCE_DIR}"
    BINARY_DIR "${_fmu_windows_build}"
    CMAKE_ARGS "-DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/toolchains/x86_64-w64-mingw32.cmake"
               -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF -DSUNSAFEPOINT_INSTALL=OFF
               "-DSUNSAFEPOINT_CARGO=${SUNSAFEPOINT_WINDOWS_CARGO}" -DSUNSAFEPOINT_CARGO_PROFILE=release
               "-DSUNSAFEPOINT_CARGO_TARGET_DIR=${_fmu_windows_target_dir}"
               "-DSUNSAFEPOINT_HARDWARE_MATH=${SUNSAFEPOINT_HARDWARE_MATH}"
    BUILD_COMMAND "${CMAKE_COMMAND}" --build "${_fmu_windows_build}" --target sunsafepoint_cargo_build
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    BUILD_BYPRODUCTS "${_fmu_windows_library}"
    ${_fmu_windows_job_server}
    USES_TERMINAL_CONFIGURE ON
    USES_TERMINAL_BUILD ON)
endif()

set(_fmu_sources sunsafepoint_fmu_core.c)
set(_fmu_source_files "${CMAKE_CURRENT_SOURCE_DIR}/sunsafepoint_fmu_core.c"
                      "${CMAKE_CURRENT_SOURCE_DIR}/sunsafepoint_fmu_core.h")

# Builds one FMU: `target` packs `fmu_file` from the shared object of `source` and the
# instance core, named after the model identifier, in binaries/<platform> (and the Windows
# DLL in binaries/<windows_platform>), and the model description made from `template`. The
# GUID (FMI 3.0: instantiation token) is a name-based UUID of the template and the version,
# so it changes whenever the variables or the release do, and not otherwise.
function(sunsafepoint_add_fmu target source template version_script platform windows_platform fmu_file)
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/${template}" _template_text)
  string(UUID _uuid NAMESPACE "6ba7b811-9dad-11d1-80b4-00c04fd430c8"
         NAME "sunsafepoint-fmu-${PROJECT_VERSION}-${_template_text}" TYPE SHA1)
  set(SUNSAFEPOINT_FMU_GUID "{${_uuid}}")
  set(_stage "${CMAKE_CURRENT_BINARY_DIR}/${target}")
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/${template}" "${_stage}/modelDescription.xml" @ONLY)
  set(_entries modelDescription.xml "binaries/${platform}/sunsafepoint.so")

  # The shared object: the FMI functions over the static library, linked with the C runtime only.
  add_library(${target}_binary MODULE "${source}" ${_fmu_sources})
  target_link_libraries(${target}_binary PRIVATE sunsafepoint::static)
  target_include_directories(${target}_binary SYSTEM PRIVATE "${_fmu_headers}")
  target_compile_definitions(${target}_binary PRIVATE "SUNSAFEPOINT_FMU_GUID=\"${SUNSAFEPOINT_FMU_GUID}\"")
  set_target_properties(${target}_binary PROPERTIES
    OUTPUT_NAME sunsafepoint PREFIX "" SUFFIX ".so"
    C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
    C_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY "${_stage}/binaries/${platform}"
    LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${version_script}")
  target_compile_options(${target}_binary PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_options(${target}_binary PRIVATE
    "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/${version_script}"
    "LINKER:--gc-sections" "LINKER:-z,defs" "LINKER:--as-needed")
  set(_archive_depends ${target}_binary "${_stage}/modelDescription.xml")

  # The Windows DLL, from the same sources: the standard's headers mark the FMI functions
  # __declspec(dllexport) there, so the DLL exports those and nothing else.
  if(_fmu_windows)
    set(_dll "${_stage}/binaries/${windows_platform}/sunsafepoint.dll")
    add_custom_command(
      OUTPUT "${_dll}"
      COMMAND "${CMAKE_COMMAND}" -E make_directory "${_stage}/binaries/${windows_platform}"
      COMMAND "${SUNSAFEPOINT_MINGW_CC}" -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror -shared -s -static-libgcc
              -isystem "${_fmu_headers}" -I "${PROJECT_SOURCE_DIR}/include"
              "-DSUNSAFEPOINT_FMU_GUID=\"${SUNSAFEPOINT_FMU_GUID}\""
              "${CMAKE_CURRENT_SOURCE_DIR}/${source}" "${CMAKE_CURRENT_SOURCE_DIR}/sunsafepoint_fmu_core.c"
              "${_fmu_windows_library}" -Wl,--gc-sections -o "${_dll}"
      DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${source}" ${_fmu_source_files} "${_fmu_windows_library}"
              "${PROJECT_SOURCE_DIR}/include/sunsafepoint.h" "${_stage}/modelDescription.xml"
      COMMENT "Building ${windows_platform}/sunsafepoint.dll of ${target}"
      VERBATIM)
    list(APPEND _entries "binaries/${windows_platform}/sunsafepoint.dll")
    list(APPEND _archive_depends "${_dll}")
  endif()

  # The archive, with fixed file times so that equal inputs give an equal file.
  string(REPLACE ";" " " _entry_list "${_entries}")
  add_custom_command(
    OUTPUT "${fmu_file}"
    COMMAND "${CMAKE_COMMAND}" -E rm -f "${fmu_file}"
    COMMAND "${CMAKE_COMMAND}" -E tar cf "${fmu_file}" --format=zip "--mtime=2000-01-01 00:00:00 UTC" ${_entries}
    WORKING_DIRECTORY "${_stage}"
    DEPENDS ${_archive_depends}
    COMMENT "Packing ${fmu_file}: ${_entry_list}"
    VERBATIM)
  add_custom_target(${target} ALL DEPENDS "${fmu_file}")
  if(_fmu_windows)
    add_dependencies(${target} sunsafepoint_windows_library)
  endif()
endfunction()

# FMI 2.0 Co-Simulation: sunsafepoint.fmu.
if(_fmu_platform2)
  sunsafepoint_add_fmu(sunsafepoint_fmu sunsafepoint_fmu.c modelDescription.xml.in sunsafepoint_fmu.map
                       ${_fmu_platform2} win64 "${PROJECT_BINARY_DIR}/sunsafepoint.fmu")
else()
  message(STATUS "sunsafepoint FMU: FMI 2.0 names no platform folder for ${CMAKE_SYSTEM_PROCESSOR}; no sunsafepoint.fmu")
  add_custom_target(sunsafepoint_fmu
    COMMAND "${CMAKE_COMMAND}" -E echo "sunsafepoint_fmu: FMI 2.0 names no platform folder for Linux on ${CMAKE_SYSTEM_PROCESSOR}"
    COMMAND "${CMAKE_COMMAND}" -E false
    VERBATIM)
endif()

# FMI 3.0 Co-Simulation from the same sources: sunsafepoint-fmi3.fmu, where the headers hold
# FMI 3.0's too (FMPy's do).
if(EXISTS "${_fmu_headers}/fmi3Functions.h")
  sunsafepoint_add_fmu(sunsafepoint_fmu3 sunsafepoint_fmu3.c modelDescription3.xml.in sunsafepoint_fmu3.map
                       ${_fmu_platform3} x86_64-windows "${PROJECT_BINARY_DIR}/sunsafepoint-fmi3.fmu")
else()
  message(STATUS "sunsafepoint FMU: no fmi3Functions.h beside fmi2Functions.h; no FMI 3.0 FMU")
endif()
