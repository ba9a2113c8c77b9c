# cross.bit_identity: runs the target's cross_check under the emulator and compares its
# output with the host's line for line: every case's hash, the policy checks and the
# summary; the lines of the painted stack (stack.c), the processor's own, are shown instead.
#   cmake -DEMULATOR=<command, |-separated> -DPROGRAM=<cross_check> -DREFERENCE=<host output>
#         -DOUTPUT=<target output> -P bit_identity.cmake
string(REPLACE "|" ";" _emulator "${EMULATOR}")
execute_process(COMMAND ${_emulator} "${PROGRAM}" OUTPUT_FILE "${OUTPUT}" RESULT_VARIABLE _status)
file(STRINGS "${REFERENCE}" _host)
file(STRINGS "${OUTPUT}" _target)
# The painted stack of the worst paths is the processor's own: left out, and shown.
list(FILTER _host EXCLUDE REGEX "^stack ")
set(_stack ${_target})
list(FILTER _stack INCLUDE REGEX "^stack ")
list(FILTER _target EXCLUDE REGEX "^stack ")
# count_lines(VAR REGEX LIST): how many lines of the list variable LIST match REGEX.
function(count_lines var regex lines)
  set(_matching ${${lines}})
  list(FILTER _matching INCLUDE REGEX "${regex}")
  list(LENGTH _matching _count)
  set(${var} ${_count} PARENT_SCOPE)
endfunction()
count_lines(_cases "^[0-9]" _host)
count_lines(_policy "^policy check .*: PASSED$" _target)
count_lines(_policy_all "^policy check " _host)
list(LENGTH _host _host_lines)
list(LENGTH _target _target_lines)
if(_cases EQUAL 0)
  message(FATAL_ERROR "no cases in the host's output ${REFERENCE}")
endif()
set(_line 0)
foreach(_h _t IN ZIP_LISTS _host _target)
  math(EXPR _line "${_line} + 1")
  if(NOT _h STREQUAL _t)
    message(FATAL_ERROR "the target's output differs from the host's at line ${_line} (exit status ${_status}):\n"
                        "  target: \"${_t}\"\n  host:   \"${_h}\"\n(${OUTPUT} against ${REFERENCE})")
  endif()
endforeach()
if(NOT _status EQUAL 0 OR NOT _host_lines EQUAL _target_lines)
  message(FATAL_ERROR "exit status ${_status}, ${_target_lines} lines against the host's ${_host_lines}")
endif()
foreach(_s IN LISTS _stack)
  message("${_s}")
endforeach()
message("policy checks ${_policy}/${_policy_all} passed, ${_cases} cases bit-identical to x86-64")
