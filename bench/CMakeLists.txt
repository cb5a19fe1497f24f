# Benchmarks: the bare GL version of lab 00 that ./sandbox bench (run_bench.py) compares the
# framework with. Built with everything else; not a test.
add_executable(bare_hello bare_hello.cpp)
target_include_directories(bare_hello PRIVATE "${OSMESA_INCLUDE_DIR}")
target_compile_definitions(bare_hello PRIVATE BARE_SHADER_DIR="${SANDBOX_SOURCE_ROOT}/shaders/00_hello")
target_compile_options(bare_hello PRIVATE -Wall -Wextra)
target_link_libraries(bare_hello PRIVATE glad glm::glm PkgConfig::EGL PkgConfig::STB ${CMAKE_DL_LIBS})
set_target_properties(bare_hello PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
