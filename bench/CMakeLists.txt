# Benchmarks: the bare GL version of lab 00 that ./sandbox bench (run_bench.py) compares the
# framework with. Built with everything else; not a test.
# It needs EGL's headers and library (its OSMesa part only common/context/osmesa_api.h).
if(NOT SANDBOX_HAVE_EGL)
  return()
endif()
add_executable(bare_hello bare_hello.cpp)
target_include_directories(bare_hello PRIVATE "${CMAKE_SOURCE_DIR}/common")
target_compile_definitions(bare_hello PRIVATE BARE_SHADER_DIR="${SANDBOX_SOURCE_ROOT}/shaders/00_hello")
target_link_libraries(bare_hello PRIVATE glad glm::glm PkgConfig::EGL PkgConfig::STB ${CMAKE_DL_LIBS})
set_target_properties(bare_hello PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
