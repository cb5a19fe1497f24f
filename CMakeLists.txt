# 3.22: Ubuntu 22.04, Gradescope's default image, builds the grader too.
cmake_minimum_required(VERSION 3.22...3.25)
project(gl_shading_sandbox LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# Every C++ target of the project's own (not glad's generated C) is -Wall -Wextra clean with
# g++ and clang++ (scripts/build-variant builds it with -Werror).
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall>
                    $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)
# ccache when present (it is optional): a rebuild after a clean or in a second clone is quick.
# The precompiled headers need its pch_defines and time_macros sloppiness to be cached.
find_program(SANDBOX_CCACHE ccache)
if(SANDBOX_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros ${SANDBOX_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_C_COMPILER_LAUNCHER})
endif()

# Every dependency is a Debian 12 package (scripts/install-deps installs them).
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(GTest REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)  # grading: the platforms' results files
# lab 06: high-dynamic-range panoramas (.exr); pkg-config finds OpenEXR 3 (Debian 12) and 2.5 (Ubuntu 22.04)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# Optional, each left out with one line that says what is lost (Linux-only or not packaged
# everywhere). OSMesa needs nothing at build time: libOSMesa is dlopen'ed at run time, with
# the few declarations of common/context/osmesa_api.h.
# sandbox_optional_module(NAME module "what is lost"): pkg-config's module as PkgConfig::NAME
# with SANDBOX_HAVE_NAME ON, or SANDBOX_HAVE_NAME OFF and one line saying what is lost.
function(sandbox_optional_module name module lost)
  pkg_check_modules(${name} QUIET IMPORTED_TARGET GLOBAL ${module})
  set(SANDBOX_HAVE_${name} ${${name}_FOUND} PARENT_SCOPE)
  if(NOT ${name}_FOUND)
    message(STATUS "No ${lost}")
  endif()
endfunction()
sandbox_optional_module(EGL egl "EGL (pkg-config egl, Debian's libegl-dev): no 'egl' headless back-end; headless runs use osmesa, or a hidden window when a display exists")
sandbox_optional_module(IMGUI imgui "Dear ImGui (pkg-config imgui, Debian's libimgui-dev): labs run in a window without the panel")

include(cmake/Glad.cmake)

# Resource root compiled in, so no path depends on the working directory.
set(SANDBOX_SOURCE_ROOT "${CMAKE_SOURCE_DIR}")

add_subdirectory(common)
include(cmake/Lab.cmake)
add_subdirectory(labs)
if(EXISTS "${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt")  # not in a handout
  add_subdirectory(bench)
endif()

enable_testing()
add_subdirectory(tests)
