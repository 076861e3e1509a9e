# ctest driver: run doxygen on the manual; fail on an error or on a warning
# that names one of our files (Doxygen warnings there mean broken references).
execute_process(COMMAND ${DOXYGEN} ${DOXYFILE} WORKING_DIRECTORY ${WORK_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "doxygen failed (${rc}):\n${err}")
endif()
if(NOT EXISTS ${WORK_DIR}/html/index.html)
  message(FATAL_ERROR "doxygen wrote no html/index.html")
endif()
string(REGEX MATCHALL "[^\n]*warning:[^\n]*" warnings "${err}")
if(warnings)
  string(REPLACE ";" "\n" warnings "${warnings}")
  message(FATAL_ERROR "doxygen warnings:\n${warnings}")
endif()
message(STATUS "user manual: ${WORK_DIR}/html/index.html")
