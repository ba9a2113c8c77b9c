# The memo's checks (section 4) and Basilisk's two extra unit cases, one program each,
# and the bad-input check of the input policy; each runs through both update entry
# points. Then the status names.
set(SUNSAFEPOINT_MEMO_CHECKS
  check1_nominal check2_no_sun check3_aligned check4_opposed check5_opposed_b1
  check6_no_sun_no_search check7_spin)
set(SUNSAFEPOINT_POLICY_CHECKS check8_bad_input check9_parameter_edits check10_overlapping_buffers)

# The C side under AddressSanitizer and UndefinedBehaviorSanitizer (gcc or clang), in a
# build directory of its own: every finding aborts the test.
option(SUNSAFEPOINT_SANITIZE "Build and run the C tests under ASan and UBSan" OFF)
set(_sunsafepoint_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# Builds every C test program: `cmake --build <dir> --target sunsafepoint_c_tests`.
add_custom_target(sunsafepoint_c_tests)

foreach(check IN LISTS SUNSAFEPOINT_MEMO_CHECKS SUNSAFEPOINT_POLICY_CHECKS)
  if(check IN_LIST SUNSAFEPOINT_POLICY_CHECKS)
    set(_group policy)
  else()
    set(_group memo)
  endif()
  add_executable(${check} ${check}.c)
  add_dependencies(sunsafepoint_c_tests ${check})
  target_link_libraries(${check} PRIVATE sunsafepoint::sunsafepoint m)
  set_target_properties(${check} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(${check} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  if(SUNSAFEPOINT_SANITIZE)
    target_compile_options(${check} PRIVATE ${_sunsafepoint_sanitize_flags})
    target_link_options(${check} PRIVATE ${_sunsafepoint_sanitize_flags})
  endif()
  foreach(wiring imu nav)
    add_test(NAME ${_group}.${check}.${wiring} COMMAND ${check} ${wiring})
    set_tests_properties(${_group}.${check}.${wiring} PROPERTIES LABELS c_tests)
    if(SUNSAFEPOINT_SANITIZE)
      set_tests_properties(${_group}.${check}.${wiring} PROPERTIES ENVIRONMENT
        "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
    endif()
  endforeach()
endforeach()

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

# No panic path reachable from the exported functions of the release library (see
# tests/no_panic_reachable.py and docs/verification.md).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME release.no_panic_reachable
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/tests/no_panic_reachable.py" "${SUNSAFEPOINT_SHARED_LIB}")
