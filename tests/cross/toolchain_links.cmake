# How the test board reads a toolchain's link settings (c_tests/boards/toolchain_links.cmake),
# on the ways a compiler driver's command line can spell them; tests/cross/boards.sh runs it:
#   cmake -P tests/cross/toolchain_links.cmake
# Prints one line per case that reads otherwise than expected, and fails if any does.
include("${CMAKE_CURRENT_LIST_DIR}/../../c_tests/boards/toolchain_links.cmake")
set(failures 0)

# expect(WHAT ACTUAL EXPECTED): counts a failure if ACTUAL is not EXPECTED.
macro(expect what actual expected)
  if(NOT "${actual}" STREQUAL "${expected}")
    message("FAIL ${what}: [${actual}], expected [${expected}]")
    math(EXPR failures "${failures} + 1")
  endif()
endmacro()

# words(FLAGS KEPT SPECS SCRIPTS NO_LIBS): _sunsafepoint_link_words's reading of FLAGS.
function(words flags kept specs scripts no_libs)
  _sunsafepoint_link_words("${flags}" got_kept got_specs got_scripts got_no_libs)
  expect("${flags}: kept" "${got_kept}" "${kept}")
  expect("${flags}: specs" "${got_specs}" "${specs}")
  expect("${flags}: scripts" "${got_scripts}" "${scripts}")
  expect("${flags}: no C library" "${got_no_libs}" "${no_libs}")
  set(failures ${failures} PARENT_SCOPE)
endfunction()

words("-mcpu=cortex-m4 --specs=nano.specs -u _printf_float"
      "-mcpu=cortex-m4;--specs=nano.specs;-u;_printf_float" "nano.specs" "" "")
words("-specs rdimon.specs -specs=/opt/arm/lib/nosys.specs" "-specs;rdimon.specs;-specs=/opt/arm/lib/nosys.specs"
      "rdimon.specs;/opt/arm/lib/nosys.specs" "" "")
words("-Tflight.ld -T other.ld -O2" "-O2" "" "flight.ld;other.ld" "")
words("-Wl,--gc-sections,-T,a.ld,-Map=x.map -Wl,--script=b.ld -Wl,-Tc.ld" "-Wl,--gc-sections,-Map=x.map" ""
      "a.ld;b.ld;c.ld" "")
words("-Xlinker -T -Xlinker d.ld -Xlinker --script=e.ld -Xlinker --gc-sections"
      "-Xlinker;--gc-sections" "" "d.ld;e.ld" "")
words("-Wl,-T -Wl,f.ld -Wl,--script -Xlinker g.ld -Wl," "" "" "f.ld;g.ld" "")
# Section addresses (-Ttext=, -Ttext-segment=) are no link script.
words("-Ttext=0x0 -Wl,-Ttext-segment=0x100 -Xlinker -Tbss=0x2000"
      "-Ttext=0x0;-Wl,-Ttext-segment=0x100;-Xlinker;-Tbss=0x2000" "" "" "")
words("-nostartfiles -nostdlib -nodefaultlibs -nolibc" "-nostartfiles;-nostdlib;-nodefaultlibs;-nolibc" "" ""
      "-nostdlib;-nodefaultlibs;-nolibc")

# The variables of the link line, and a script's variable rewritten without it (quoting kept).
set(CMAKE_BUILD_TYPE Release)
set(CMAKE_C_FLAGS "-mthumb --specs=nano.specs")
set(CMAKE_EXE_LINKER_FLAGS "\"-Wl,-Map=a b.map\" -T flight.ld")
set(CMAKE_EXE_LINKER_FLAGS_RELEASE "--specs=rdimon.specs -Wl,-T,release.ld,--gc-sections")
set(CMAKE_EXE_LINKER_FLAGS_DEBUG "--specs=nosys.specs") # not the build type's: not read
_sunsafepoint_toolchain_links(found)
expect("specs" "${found_SPECS}"
       "--specs=nano.specs (CMAKE_C_FLAGS);--specs=rdimon.specs (CMAKE_EXE_LINKER_FLAGS_RELEASE)")
expect("rdimon" "${found_RDIMON}" "Release")
expect("nosys" "${found_NOSYS}" "")
expect("scripts" "${found_SCRIPTS}"
       "-T flight.ld (CMAKE_EXE_LINKER_FLAGS);-T release.ld (CMAKE_EXE_LINKER_FLAGS_RELEASE)")
expect("CMAKE_EXE_LINKER_FLAGS without its script" "${CMAKE_EXE_LINKER_FLAGS}" "\"-Wl,-Map=a b.map\"")
expect("CMAKE_EXE_LINKER_FLAGS_RELEASE without its script" "${CMAKE_EXE_LINKER_FLAGS_RELEASE}"
       "--specs=rdimon.specs -Wl,--gc-sections")
expect("CMAKE_C_FLAGS untouched" "${CMAKE_C_FLAGS}" "-mthumb --specs=nano.specs")

set(CMAKE_C_FLAGS "")
set(CMAKE_EXE_LINKER_FLAGS "-specs rdimon.specs")
set(CMAKE_EXE_LINKER_FLAGS_RELEASE "-nostdlib --specs=nosys.specs")
_sunsafepoint_toolchain_links(found)
expect("rdimon in every link" "${found_RDIMON}" "ALL")
expect("nosys" "${found_NOSYS}" "--specs=nosys.specs (CMAKE_EXE_LINKER_FLAGS_RELEASE)")
expect("no C library" "${found_NO_LIBS}" "-nostdlib (CMAKE_EXE_LINKER_FLAGS_RELEASE)")

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} readings of toolchain flags not as expected")
endif()
