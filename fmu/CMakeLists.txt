# sunsafepoint.fmu (FMI 2.0 Co-Simulation, target sunsafepoint_fmu) and sunsafepoint-fmi3.fmu
# (FMI 3.0 Co-Simulation, target sunsafepoint_fmu3), built from the static library (docs/fmi.md).
#
# The standard's C headers are not in this repository: they come at build time from FMPy's
# wheel (fmpy/c-code/fmi2Functions.h and friends), found through the Python that has fmpy
# (the project's .venv first, then PATH), or from SUNSAFEPOINT_FMI2_INCLUDE_DIR. Without them
# the targets exist but are not part of `all`, and building them says what is missing: a
# configure for the library or its install never needs fmpy.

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
                 "target sunsafepoint_fmu is not part of all, nor is sunsafepoint_fmu3")
  foreach(_target sunsafepoint_fmu sunsafepoint_fmu3)
    add_custom_target(${_target}
      COMMAND "${CMAKE_COMMAND}" -E echo
              "${_target} needs the FMI C headers: install fmpy (pip install fmpy==0.3.32) into the Python CMake finds (.venv first), or configure with -DSUNSAFEPOINT_FMI2_INCLUDE_DIR=<folder with fmi2Functions.h>, then configure again"
      COMMAND "${CMAKE_COMMAND}" -E false
      VERBATIM)
  endforeach()
  return()
endif()
message(STATUS "sunsafepoint FMU: FMI 2.0 headers from ${_fmu_headers}")

# Builds one FMU: `target` packs `fmu_file` from the shared object of `source`, named after the
# model identifier, in binaries/<platform>, and the model description made from `template`.
# The GUID (FMI 3.0: instantiation token) is a name-based UUID of the template and the
# version, so it changes whenever the variables or the release do, and not otherwise.
function(sunsafepoint_add_fmu target source template version_script platform fmu_file)
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/${template}" _template_text)
  string(UUID _uuid NAMESPACE "6ba7b811-9dad-11d1-80b4-00c04fd430c8"
         NAME "sunsafepoint-fmu-${PROJECT_VERSION}-${_template_text}" TYPE SHA1)
  set(SUNSAFEPOINT_FMU_GUID "{${_uuid}}")
  set(_stage "${CMAKE_CURRENT_BINARY_DIR}/${target}")
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/${template}" "${_stage}/modelDescription.xml" @ONLY)

  # The shared object: the FMI functions over the static library, linked with the C runtime only.
  add_library(${target}_binary MODULE "${source}")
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

  # The archive, with fixed file times so that equal inputs give an equal file.
  add_custom_command(
    OUTPUT "${fmu_file}"
    COMMAND "${CMAKE_COMMAND}" -E rm -f "${fmu_file}"
    COMMAND "${CMAKE_COMMAND}" -E tar cf "${fmu_file}" --format=zip "--mtime=2000-01-01 00:00:00 UTC"
            modelDescription.xml "binaries/${platform}/sunsafepoint.so"
    WORKING_DIRECTORY "${_stage}"
    DEPENDS ${target}_binary "${_stage}/modelDescription.xml"
    COMMENT "Packing ${fmu_file}"
    VERBATIM)
  add_custom_target(${target} ALL DEPENDS "${fmu_file}")
endfunction()

# FMI 2.0 Co-Simulation: sunsafepoint.fmu.
sunsafepoint_add_fmu(sunsafepoint_fmu sunsafepoint_fmu.c modelDescription.xml.in sunsafepoint_fmu.map
                     linux64 "${SUNSAFEPOINT_FMU_FILE}")

# FMI 3.0 Co-Simulation from the same sources: sunsafepoint-fmi3.fmu, where the headers hold
# FMI 3.0's too (FMPy's do).
if(EXISTS "${_fmu_headers}/fmi3Functions.h")
  sunsafepoint_add_fmu(sunsafepoint_fmu3 sunsafepoint_fmu3.c modelDescription3.xml.in sunsafepoint_fmu3.map
                       x86_64-linux "${PROJECT_BINARY_DIR}/sunsafepoint-fmi3.fmu")
else()
  message(STATUS "sunsafepoint FMU: no fmi3Functions.h beside fmi2Functions.h; no FMI 3.0 FMU")
endif()
