# Writes a CTest file with one test per GoogleTest suite of an executable (run after it is
# built): `EXE --gtest_filter=SUITE.*`. A suite's tests then share one process, so a program
# whose start-up is dear (OpenImageIO, Assimp) starts once per suite, not once per TEST.
# Arguments: -D EXE=path -D OUT=file.cmake -D TIMEOUT=seconds
execute_process(COMMAND "${EXE}" --gtest_list_tests
                OUTPUT_VARIABLE listing RESULT_VARIABLE status TIMEOUT 60)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${EXE} --gtest_list_tests failed (${status}):\n${listing}")
endif()
string(REPLACE "\n" ";" lines "${listing}")
set(script "")
foreach(line IN LISTS lines)
  # A suite's line starts in the first column and its name ends with a dot ("Suite." or
  # "Prefix/Suite.", maybe followed by "  # TypeParam = ..."); its tests are indented.
  if(line MATCHES "^([A-Za-z_][A-Za-z0-9_/]*)\\.( .*)?$")
    set(suite "${CMAKE_MATCH_1}")
    string(APPEND script
      "add_test([=[${suite}]=] [=[${EXE}]=] [=[--gtest_filter=${suite}.*]=])\n"
      "set_tests_properties([=[${suite}]=] PROPERTIES TIMEOUT ${TIMEOUT} ENVIRONMENT SR_FP_TRAP=1)\n")
  endif()
endforeach()
if(script STREQUAL "")
  message(FATAL_ERROR "${EXE} lists no test suite")
endif()
file(WRITE "${OUT}" "${script}")
