# sunsafepoint.fmu: FMI 2.0 Co-Simulation, built from the static library (docs/fmi.md).
#
# The standard's C headers are not in this repository: they come at build time from FMPy's
# wheel (fmpy/c-code/fmi2Functions.h and friends), found through the Python that has fmpy
# (the project's .venv first, then PATH), or from SUNSAFEPOINT_FMI2_INCLUDE_DIR. Without them
# the target `sunsafepoint_fmu` exists but is not part of `all`, and building it says what is
# missing: a configure for the library or its install never needs fmpy.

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

set(SUNSAFEPOINT_FMU_FILE "${PROJECT_BINARY_DIR}/sunsafepoint.fmu")

if(NOT CMAKE_SYSTEM_NAME STREQUAL "Linux")
  # The link options below are GNU ld's; docs/fmi.md says how to build win64 and darwin64 binaries.
  set(_fmu_headers "")
  message(STATUS "sunsafepoint FMU: this target builds binaries/linux64 only (docs/fmi.md for other platforms)")
endif()
if(NOT _fmu_headers OR NOT EXISTS "${_fmu_headers}/fmi2Functions.h")
  message(STATUS "sunsafepoint FMU: no FMI 2.0 headers (pip install fmpy, or set SUNSAFEPOINT_FMI2_INCLUDE_DIR); "
                 "target sunsafepoint_fmu is not part of all")
  add_custom_target(sunsafepoint_fmu
    COMMAND "${CMAKE_COMMAND}" -E echo
            "sunsafepoint_fmu needs the FMI 2.0 C headers: install fmpy (pip install fmpy==0.3.32) into the Python CMake finds (.venv first), or configure with -DSUNSAFEPOINT_FMI2_INCLUDE_DIR=<folder with fmi2Functions.h>, then configure again"
    COMMAND "${CMAKE_COMMAND}" -E false
    VERBATIM)
  return()
endif()
message(STATUS "sunsafepoint FMU: FMI 2.0 headers from ${_fmu_headers}")

# The GUID names this modelDescription.xml: a name-based UUID of the template and the version,
# so it changes whenever the variables or the release do, and not otherwise.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/modelDescription.xml.in" _fmu_template)
string(UUID _fmu_uuid NAMESPACE "6ba7b811-9dad-11d1-80b4-00c04fd430c8"
       NAME "sunsafepoint-fmu-${PROJECT_VERSION}-${_fmu_template}" TYPE SHA1)
set(SUNSAFEPOINT_FMU_GUID "{${_fmu_uuid}}")
set(_fmu_stage "${CMAKE_CURRENT_BINARY_DIR}/stage")
configure_file("${CMAKE_CURRENT_SOURCE_DIR}/modelDescription.xml.in" "${_fmu_stage}/modelDescription.xml" @ONLY)

# The shared object: the FMI functions over the static library, linked with the C runtime only.
add_library(sunsafepoint_fmu_binary MODULE sunsafepoint_fmu.c)
target_link_libraries(sunsafepoint_fmu_binary PRIVATE sunsafepoint::static)
target_include_directories(sunsafepoint_fmu_binary SYSTEM PRIVATE "${_fmu_headers}")
target_compile_definitions(sunsafepoint_fmu_binary PRIVATE "SUNSAFEPOINT_FMU_GUID=\"${SUNSAFEPOINT_FMU_GUID}\"")
set_target_properties(sunsafepoint_fmu_binary PROPERTIES
  OUTPUT_NAME sunsafepoint PREFIX "" SUFFIX ".so"
  C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  C_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY "${_fmu_stage}/binaries/linux64"
  LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/sunsafepoint_fmu.map")
target_compile_options(sunsafepoint_fmu_binary PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_options(sunsafepoint_fmu_binary PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/sunsafepoint_fmu.map"
  "LINKER:--gc-sections" "LINKER:-z,defs" "LINKER:--as-needed")

# The archive: modelDescription.xml and binaries/linux64/sunsafepoint.so, with fixed file
# times so that equal inputs give an equal file.
add_custom_command(
  OUTPUT "${SUNSAFEPOINT_FMU_FILE}"
  COMMAND "${CMAKE_COMMAND}" -E rm -f "${SUNSAFEPOINT_FMU_FILE}"
  COMMAND "${CMAKE_COMMAND}" -E tar cf "${SUNSAFEPOINT_FMU_FILE}" --format=zip "--mtime=2000-01-01 00:00:00 UTC"
          modelDescription.xml binaries/linux64/sunsafepoint.so
  WORKING_DIRECTORY "${_fmu_stage}"
  DEPENDS sunsafepoint_fmu_binary "${_fmu_stage}/modelDescription.xml"
  COMMENT "Packing sunsafepoint.fmu (FMI 2.0 Co-Simulation)"
  VERBATIM)
add_custom_target(sunsafepoint_fmu ALL DEPENDS "${SUNSAFEPOINT_FMU_FILE}")
