# Three test programs, one per kind of test; each is built from every .cpp in its folder.
#   unit/ : common/ without GL              -> ctest "unit"
#   gl/   : needs a GL context              -> ctest "gl.osmesa", "gl.egl"
#   cli/  : runs the lab programs as a student would -> ctest "cli.osmesa", "cli.egl"
# Every test that uses GL runs once per headless back-end, chosen by $SANDBOX_GL.
set(SANDBOX_HEADLESS_BACKENDS osmesa egl)

function(sandbox_add_test_program name folder)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp")
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE sandbox_common GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SANDBOX_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SANDBOX_LAB_DIR="${CMAKE_BINARY_DIR}/bin")
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support")
endfunction()

# One ctest entry per headless back-end for a GL test program.
function(sandbox_add_backend_tests prefix program timeout)
  foreach(backend IN LISTS SANDBOX_HEADLESS_BACKENDS)
    add_test(NAME ${prefix}.${backend} COMMAND ${program})
    set_tests_properties(${prefix}.${backend} PROPERTIES ENVIRONMENT "SANDBOX_GL=${backend}" TIMEOUT ${timeout})
  endforeach()
endfunction()

sandbox_add_test_program(unit_tests unit)
add_test(NAME unit COMMAND unit_tests)

sandbox_add_test_program(gl_tests gl)
sandbox_add_backend_tests(gl gl_tests 300)

sandbox_add_test_program(cli_tests cli)
target_include_directories(cli_tests PRIVATE "${CMAKE_SOURCE_DIR}/labs/00_hello")
get_property(lab_targets GLOBAL PROPERTY SANDBOX_LAB_TARGETS)
add_dependencies(cli_tests ${lab_targets})
sandbox_add_backend_tests(cli cli_tests 600)
