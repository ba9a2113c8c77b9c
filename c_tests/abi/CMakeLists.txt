# Header and ABI hygiene: the header on its own in each C and C++ standard, a C++ program,
# the version macros and function against Cargo.toml, the Legacy Code Tool call sequence,
# the shared library's exports and SONAME, the payload layouts against Basilisk's own
# headers, and those headers sharing a translation unit with ours.
enable_language(CXX)

set(_strict -Wall -Wextra -Wpedantic -Werror)

# The header as the whole translation unit, so it cannot lean on anything included before.
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  foreach(std c99 c11 c++11 c++17)
    if(std MATCHES "^c\\+\\+")
      set(_compiler "${CMAKE_CXX_COMPILER}")
      set(_language c++)
    else()
      set(_compiler "${CMAKE_C_COMPILER}")
      set(_language c)
    endif()
    add_test(NAME abi.header_alone.${std}
      COMMAND "${CMAKE_COMMAND}" -DCOMPILER=${_compiler} -DLANGUAGE=${_language} -DSTD=${std}
              -DHEADER=${SUNSAFEPOINT_INCLUDE_DIR}/sunsafepoint.h
              -P "${CMAKE_CURRENT_SOURCE_DIR}/header_alone.cmake")
  endforeach()
else()
  message(WARNING "abi.header_alone tests need a GCC- or Clang-compatible compiler; not registered")
endif()

# A C++11 program against each library: the memo's nominal check through both entry points.
foreach(kind static shared)
  add_executable(abi_cxx_program_${kind} cxx_program.cpp)
  target_link_libraries(abi_cxx_program_${kind} PRIVATE sunsafepoint::${kind})
  set_target_properties(abi_cxx_program_${kind} PROPERTIES
    CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(abi_cxx_program_${kind} PRIVATE ${_strict})
  add_test(NAME abi.cxx_program.${kind} COMMAND abi_cxx_program_${kind})
endforeach()

# The version macros and SunSafePoint_version() against the version CMake read from
# Cargo.toml, for the library of each kind.
foreach(kind static shared)
  add_executable(abi_version_${kind} version.c)
  target_link_libraries(abi_version_${kind} PRIVATE sunsafepoint::${kind})
  target_compile_definitions(abi_version_${kind} PRIVATE
    CARGO_VERSION_MAJOR=${PROJECT_VERSION_MAJOR} CARGO_VERSION_MINOR=${PROJECT_VERSION_MINOR}
    CARGO_VERSION_PATCH=${PROJECT_VERSION_PATCH} "CARGO_VERSION_STRING=\"${PROJECT_VERSION}\"")
  set_target_properties(abi_version_${kind} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(abi_version_${kind} PRIVATE ${_strict})
  add_test(NAME abi.version.${kind} COMMAND abi_version_${kind})
endforeach()

# The Simulink Legacy Code Tool glue (examples/simulink), called as a generated model calls the
# blocks of docs/simulink.md.
add_executable(abi_lct_sequence lct_sequence.c "${PROJECT_SOURCE_DIR}/examples/simulink/sunsafepoint_lct.c")
target_include_directories(abi_lct_sequence PRIVATE "${PROJECT_SOURCE_DIR}/examples/simulink")
target_link_libraries(abi_lct_sequence PRIVATE sunsafepoint::static m)
set_target_properties(abi_lct_sequence PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(abi_lct_sequence PRIVATE ${_strict})
add_test(NAME abi.lct_sequence COMMAND abi_lct_sequence)

# The shared library exports exactly the header's functions, under the SONAME with the
# major version.
foreach(tool NM OBJDUMP)
  if(NOT CMAKE_${tool})
    string(TOLOWER ${tool} _tool)
    find_program(CMAKE_${tool} ${_tool} REQUIRED)
  endif()
endforeach()
add_test(NAME abi.shared_exports
  COMMAND "${CMAKE_COMMAND}" -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP}
          -DLIBRARY=${SUNSAFEPOINT_SHARED_LIB} -DSONAME=${SUNSAFEPOINT_SONAME}
          -DHEADER=${SUNSAFEPOINT_INCLUDE_DIR}/sunsafepoint.h
          -P "${CMAKE_CURRENT_SOURCE_DIR}/exports.cmake")

# Basilisk's payload headers come from bsk-sdk, found through the Python that has it.
find_program(SUNSAFEPOINT_PYTHON NAMES python3 python HINTS "${PROJECT_SOURCE_DIR}/.venv/bin")
if(SUNSAFEPOINT_PYTHON)
  execute_process(
    COMMAND "${SUNSAFEPOINT_PYTHON}" -c "import bsk_sdk, os; print(os.path.dirname(bsk_sdk.__file__))"
    OUTPUT_VARIABLE _bsk_sdk_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _bsk_sdk_found)
endif()
set(_bsk_include_dir "${_bsk_sdk_dir}/include/Basilisk")
set(_bsk_payload_dir "${_bsk_include_dir}/architecture/msgPayloadDefC")
if(SUNSAFEPOINT_PYTHON AND _bsk_sdk_found EQUAL 0 AND EXISTS "${_bsk_payload_dir}/NavAttMsgPayload.h")
  # Payload layouts: ours and bsk-sdk's headers in separate translation units, each filling
  # a table of offsets, sizes and types that a third one compares.
  add_library(abi_layout_basilisk OBJECT layout_basilisk.c)
  target_include_directories(abi_layout_basilisk PRIVATE "${_bsk_payload_dir}")
  add_library(abi_layout_ours OBJECT layout_ours.c)
  target_include_directories(abi_layout_ours PRIVATE "${SUNSAFEPOINT_INCLUDE_DIR}")
  add_executable(abi_payload_layout layout_main.c
    $<TARGET_OBJECTS:abi_layout_basilisk> $<TARGET_OBJECTS:abi_layout_ours>)
  foreach(target abi_layout_basilisk abi_layout_ours abi_payload_layout)
    set_target_properties(${target} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    target_compile_options(${target} PRIVATE ${_strict})
  endforeach()
  add_test(NAME abi.payload_layout COMMAND abi_payload_layout)

  # Basilisk's payload headers and ours in one translation unit, C99 and C++11, each order,
  # with Basilisk-typed payloads passed to the update functions.
  foreach(lang c cxx)
    if(lang STREQUAL "c")
      set(_source basilisk_headers.c)
      set(_standard C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    else()
      set(_source basilisk_headers.cpp)
      set(_standard CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
    endif()
    foreach(order basilisk_first ours_first)
      set(_target abi_basilisk_headers_${lang}_${order})
      add_executable(${_target} ${_source})
      target_include_directories(${_target} PRIVATE "${_bsk_include_dir}" "${PROJECT_SOURCE_DIR}/c_tests/memo")
      target_link_libraries(${_target} PRIVATE sunsafepoint::static m)
      if(order STREQUAL "basilisk_first")
        target_compile_definitions(${_target} PRIVATE BASILISK_FIRST=1)
      else()
        target_compile_definitions(${_target} PRIVATE BASILISK_FIRST=0)
      endif()
      set_target_properties(${_target} PROPERTIES ${_standard})
      target_compile_options(${_target} PRIVATE ${_strict})
      add_test(NAME abi.basilisk_headers.${lang}.${order} COMMAND ${_target})
    endforeach()
  endforeach()
else()
  message(WARNING "bsk_sdk not importable by ${SUNSAFEPOINT_PYTHON}: abi.payload_layout and "
                  "abi.basilisk_headers will fail (run .ci/test-all.sh, which installs it into .venv)")
  add_test(NAME abi.payload_layout COMMAND "${CMAKE_COMMAND}" -E false)
  add_test(NAME abi.basilisk_headers COMMAND "${CMAKE_COMMAND}" -E false)
endif()

# SunSafePoint_statusName against the header's constant names.
add_executable(status_name status_name.c)
add_dependencies(sunsafepoint_c_tests status_name)
target_link_libraries(status_name PRIVATE sunsafepoint::sunsafepoint)
set_target_properties(status_name PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(status_name PRIVATE -Wall -Wextra -Wpedantic -Werror)
if(SUNSAFEPOINT_SANITIZE)
  target_compile_options(status_name PRIVATE ${_sunsafepoint_sanitize_flags})
  target_link_options(status_name PRIVATE ${_sunsafepoint_sanitize_flags})
endif()
add_test(NAME abi.status_name COMMAND status_name)
set_tests_properties(abi.status_name PROPERTIES LABELS c_tests)
