# Unit tests of common/ that need no GL context.
file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
add_executable(unit_tests ${UNIT_TEST_SOURCES})
target_link_libraries(unit_tests PRIVATE sandbox_common GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE SANDBOX_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_test(NAME unit COMMAND unit_tests)

# Tests that need a GL context: every one runs under each headless back-end.
set(SANDBOX_HEADLESS_BACKENDS osmesa egl)
file(GLOB GL_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp")
add_executable(gl_tests ${GL_TEST_SOURCES})
target_link_libraries(gl_tests PRIVATE sandbox_common GTest::gtest_main)
target_compile_definitions(gl_tests PRIVATE SANDBOX_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
foreach(backend IN LISTS SANDBOX_HEADLESS_BACKENDS)
  add_test(NAME gl.${backend} COMMAND gl_tests)
  set_tests_properties(gl.${backend} PROPERTIES ENVIRONMENT "SANDBOX_GL=${backend}" TIMEOUT 300)
endforeach()

# Whole-program tests: run lab binaries as a student would, check exit codes, messages, PNGs.
file(GLOB CLI_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
if(NOT CLI_TEST_SOURCES)
  return()
endif()
add_executable(cli_tests ${CLI_TEST_SOURCES})
target_link_libraries(cli_tests PRIVATE sandbox_common GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  SANDBOX_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SANDBOX_LAB_DIR="${CMAKE_BINARY_DIR}/bin")
target_include_directories(cli_tests PRIVATE "${CMAKE_SOURCE_DIR}/labs/00_hello")
get_property(lab_targets GLOBAL PROPERTY SANDBOX_LAB_TARGETS)
if(lab_targets)
  add_dependencies(cli_tests ${lab_targets})
endif()
foreach(backend IN LISTS SANDBOX_HEADLESS_BACKENDS)
  add_test(NAME cli.${backend} COMMAND cli_tests)
  set_tests_properties(cli.${backend} PROPERTIES ENVIRONMENT "SANDBOX_GL=${backend}" TIMEOUT 600)
endforeach()
