# The memo's checks (section 4) and Basilisk's two extra unit cases, one program each,
# and the checks of the input policy (bad input, parameter edits, overlapping buffers);
# each runs through both update entry points. No libm: their maths is
# tests/support/c/portable_math.h, so that they run on every target (c_tests/boards/).
set(SUNSAFEPOINT_MEMO_CHECKS
  check1_nominal check2_no_sun check3_aligned check4_opposed check5_opposed_b1
  check6_no_sun_no_search check7_spin)
set(SUNSAFEPOINT_POLICY_CHECKS check8_bad_input check9_parameter_edits check10_overlapping_buffers)

foreach(check IN LISTS SUNSAFEPOINT_MEMO_CHECKS SUNSAFEPOINT_POLICY_CHECKS)
  if(check IN_LIST SUNSAFEPOINT_POLICY_CHECKS)
    set(_group policy)
  else()
    set(_group memo)
  endif()
  add_executable(${check} ${check}.c)
  add_dependencies(sunsafepoint_c_tests ${check})
  target_link_libraries(${check} PRIVATE sunsafepoint::sunsafepoint)
  if(TARGET sunsafepoint_test_board)
    target_link_libraries(${check} PRIVATE sunsafepoint_test_board)
  endif()
  set_target_properties(${check} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(${check} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  if(SUNSAFEPOINT_SANITIZE)
    target_compile_options(${check} PRIVATE ${_sunsafepoint_sanitize_flags})
    target_link_options(${check} PRIVATE ${_sunsafepoint_sanitize_flags})
  endif()
  foreach(wiring imu nav)
    add_test(NAME ${_group}.${check}.${wiring} COMMAND ${check} ${wiring})
    # A time limit: a bare-metal image that hangs keeps its emulator running.
    set_tests_properties(${_group}.${check}.${wiring} PROPERTIES LABELS c_tests TIMEOUT 300)
    if(SUNSAFEPOINT_SANITIZE)
      set_tests_properties(${_group}.${check}.${wiring} PROPERTIES ENVIRONMENT
        "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
    endif()
  endforeach()
endforeach()
