# One folder per lab, in lecture order; sandbox_add_lab (cmake/Lab.cmake) makes each target.
file(GLOB LAB_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*")
list(SORT LAB_DIRS)
foreach(dir IN LISTS LAB_DIRS)
  if(EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()
