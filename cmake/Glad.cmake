# The GL 3.3 core loader, generated with Debian's python3-glad at configure time;
# --reproducible uses the specification bundled with the package: no network. A machine
# without glad (Gradescope's Ubuntu image) is given one generated here: -DSANDBOX_GLAD_DIR=DIR
# with DIR/include and DIR/src/gl.c (./sandbox autograder gradescope ships it).
set(SANDBOX_GLAD_DIR "" CACHE PATH "a generated glad loader (include/, src/gl.c) instead of running glad")
if(SANDBOX_GLAD_DIR)
  set(GLAD_OUT "${SANDBOX_GLAD_DIR}")
  if(NOT EXISTS "${GLAD_OUT}/src/gl.c")
    message(FATAL_ERROR "SANDBOX_GLAD_DIR=${GLAD_OUT}: no src/gl.c there")
  endif()
else()
  find_program(GLAD_EXECUTABLE glad REQUIRED)
  set(GLAD_OUT "${CMAKE_BINARY_DIR}/glad")
  set(GLAD_ARGS --quiet --reproducible --api gl:core=3.3 --out-path "${GLAD_OUT}" c)
  if(NOT EXISTS "${GLAD_OUT}/src/gl.c")
    execute_process(COMMAND "${GLAD_EXECUTABLE}" ${GLAD_ARGS}
                    RESULT_VARIABLE glad_result ERROR_VARIABLE glad_error)
    if(NOT glad_result EQUAL 0)
      message(FATAL_ERROR "glad failed to generate the GL loader: ${glad_error}")
    endif()
  endif()
endif()
add_library(glad STATIC "${GLAD_OUT}/src/gl.c")
target_include_directories(glad PUBLIC "${GLAD_OUT}/include")
set_target_properties(glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
