# sandbox_add_lab(NAME src...): one lab. Its sources (main.cpp holds the Lab class and
# SANDBOX_LAB) become an object library lab_NAME, linked into the program build/bin/NAME
# with the shared labs/lab_main.cpp, and into the grader, which runs every lab in-process.
# Every lab is made by this one function.
function(sandbox_add_lab name)
  add_library(lab_${name} OBJECT ${ARGN})
  target_link_libraries(lab_${name} PUBLIC sandbox_common)
  # Private: every lab has a scene.h; others include it as "NN_name/scene.h" from labs/.
  target_include_directories(lab_${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_options(lab_${name} PRIVATE -Wall -Wextra)
  add_executable(${name} "${PROJECT_SOURCE_DIR}/labs/lab_main.cpp")
  target_link_libraries(${name} PRIVATE lab_${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  set_property(GLOBAL APPEND PROPERTY SANDBOX_LAB_TARGETS ${name})
endfunction()
