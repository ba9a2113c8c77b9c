# The memo's checks (section 4) and Basilisk's two extra unit cases, one program each,
# each run through both update entry points.
set(SUNSAFEPOINT_MEMO_CHECKS
  check1_nominal check2_no_sun check3_aligned check4_opposed check5_opposed_b1
  check6_no_sun_no_search check7_spin)

foreach(check IN LISTS SUNSAFEPOINT_MEMO_CHECKS)
  add_executable(${check} ${check}.c)
  target_link_libraries(${check} PRIVATE sunsafepoint::sunsafepoint m)
  set_target_properties(${check} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(${check} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  foreach(wiring imu nav)
    add_test(NAME memo.${check}.${wiring} COMMAND ${check} ${wiring})
  endforeach()
endforeach()
