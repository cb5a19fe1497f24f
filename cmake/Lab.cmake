# sandbox_add_lab(NAME src...): one lab program, linked to the framework, written to
# build/bin/<NAME>. Every lab is made by this one function.
function(sandbox_add_lab name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sandbox_common)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE SANDBOX_LAB_NAME="${name}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  set_property(GLOBAL APPEND PROPERTY SANDBOX_LAB_TARGETS ${name})
endfunction()
