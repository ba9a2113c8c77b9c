# cmake -DREADELF=<readelf> -DLIBRARY=<libsunsafepoint.a> -DPROBE=<the C compiler's object>
#       -DSTAMP=<file for the verdict> -P SunsafepointCheckObjects.cmake
# The build step after cargo in a cross build: fails, naming each attribute, and removes the
# library when one of its objects asks more of the processor than the C compiler's object
# allows (sunsafepoint_check_library).
include("${CMAKE_CURRENT_LIST_DIR}/SunsafepointRustTarget.cmake")
sunsafepoint_check_library("${READELF}" "${LIBRARY}" "${PROBE}" "${STAMP}")
