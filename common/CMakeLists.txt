# The framework library every lab links. One folder per concern; each folder's
# sources are picked up here so adding a file needs no edit.
file(GLOB_RECURSE COMMON_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
# An optional dependency's file, or its stand-in NAME_none.cpp where the dependency is absent.
function(sandbox_pick_source have file)
  get_filename_component(stem "${file}" NAME_WE)
  if(${have})
    set(dropped "${stem}_none.cpp")
  else()
    set(dropped "${stem}.cpp")
  endif()
  list(FILTER COMMON_SOURCES EXCLUDE REGEX "/${dropped}$")
  set(COMMON_SOURCES "${COMMON_SOURCES}" PARENT_SCOPE)
endfunction()
sandbox_pick_source(SANDBOX_HAVE_EGL context/context_egl.cpp)  # none: createEglContext says so
sandbox_pick_source(SANDBOX_HAVE_IMGUI app/panel.cpp)          # none: a window without the panel
add_library(sandbox_common STATIC ${COMMON_SOURCES})
target_include_directories(sandbox_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(sandbox_common PUBLIC
  SANDBOX_SOURCE_ROOT="${SANDBOX_SOURCE_ROOT}"
  GLFW_INCLUDE_NONE)
# Compiled in batches of files (a unity build), which saves each batch parsing the same headers
# again: file-local names must differ across the library's files.
set_target_properties(sandbox_common PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
# GLM, the GL loader and the standard library, parsed once for the framework and every lab
# (cmake/Lab.cmake reuses it). A header is only used with the macros it was made with, so
# every user compiles with -pthread (_REENTRANT), as OpenEXR's flags make this library.
target_compile_options(sandbox_common PUBLIC -pthread)
target_precompile_headers(sandbox_common PRIVATE <glm/glm.hpp> <glm/gtc/matrix_transform.hpp> "gl/gl.h"
                          <deque> <functional> <map> <memory> <optional> <string> <variant> <vector>)
target_link_libraries(sandbox_common
  PUBLIC glad glm::glm
  PRIVATE glfw PkgConfig::STB tinyobjloader::tinyobjloader PkgConfig::OPENEXR nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
if(SANDBOX_HAVE_EGL)
  target_link_libraries(sandbox_common PRIVATE PkgConfig::EGL)
endif()
# The window's panel: Debian's Dear ImGui (libimgui-dev), with its GLFW and OpenGL 3 back-ends.
if(SANDBOX_HAVE_IMGUI)
  target_link_libraries(sandbox_common PRIVATE PkgConfig::IMGUI)
endif()
