# sandbox_add_lab(NAME src... [STUDENT_CPP file...] [SOLUTION_RENAMES fn=referenceFn...])
# One lab. Its sources (main.cpp holds the Lab class and SANDBOX_LAB) become an object
# library lab_NAME, linked into the program build/bin/NAME with the shared labs/lab_main.cpp,
# and into the grader, which runs every lab in-process. Every lab is made by this function.
#
# STUDENT_CPP: the lab's student C++ files (in the lab folder). They are an object library of
# their own, lab_NAME_student, linked into the lab program only: the grader compiles a
# student's C++ in a scratch folder of its own, so a file that does not build costs that
# lab's C++ tests, not the grader. The reference solution of each, labs/solutions/NAME/<file>,
# is compiled into lab_NAME with its functions renamed (SOLUTION_RENAMES), so the lab can
# offer --solution for its C++ too.
function(sandbox_add_lab name)
  cmake_parse_arguments(LAB "" "" "STUDENT_CPP;SOLUTION_RENAMES" ${ARGN})
  set(solutions "")
  foreach(file IN LISTS LAB_STUDENT_CPP)
    set(solution "${PROJECT_SOURCE_DIR}/labs/solutions/${name}/${file}")
    if(EXISTS "${solution}")  # a handout has no solutions
      list(APPEND solutions "${solution}")
      set_source_files_properties("${solution}" PROPERTIES COMPILE_DEFINITIONS "${LAB_SOLUTION_RENAMES}")
    endif()
  endforeach()
  add_library(lab_${name} OBJECT ${LAB_UNPARSED_ARGUMENTS} ${solutions})
  target_link_libraries(lab_${name} PUBLIC sandbox_common)
  # Private: every lab has a scene.h; others include it as "NN_name/scene.h" from labs/.
  target_include_directories(lab_${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_precompile_headers(lab_${name} REUSE_FROM sandbox_common)

  add_executable(${name} "${PROJECT_SOURCE_DIR}/labs/lab_main.cpp")
  target_link_libraries(${name} PRIVATE lab_${name})
  if(LAB_STUDENT_CPP)
    add_library(lab_${name}_student OBJECT ${LAB_STUDENT_CPP})
    target_link_libraries(lab_${name}_student PUBLIC sandbox_common)
    target_include_directories(lab_${name}_student PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(${name} PRIVATE lab_${name}_student)
    set_property(GLOBAL APPEND PROPERTY SANDBOX_STUDENT_CPP_TARGETS lab_${name}_student)
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  set_property(GLOBAL APPEND PROPERTY SANDBOX_LAB_TARGETS ${name})
endfunction()
