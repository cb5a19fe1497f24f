# Three test programs, one per kind of test; each is built from every .cpp in its folder.
#   unit/ : common/ without GL              -> ctest "unit"
#   gl/   : needs a GL context              -> ctest "gl.osmesa", "gl.egl"
#   cli/  : runs the lab programs as a student would -> ctest "cli.osmesa", "cli.egl"
# Every test that uses GL runs once per headless back-end, chosen by $SANDBOX_GL: each one this
# build has and this machine can start (osmesa: libOSMesa, which Mesa 25.1 removed).
set(SANDBOX_HEADLESS_BACKENDS "")
find_library(SANDBOX_OSMESA_LIBRARY NAMES OSMesa libOSMesa.so.8 libOSMesa.so.6)
if(SANDBOX_OSMESA_LIBRARY)
  list(APPEND SANDBOX_HEADLESS_BACKENDS osmesa)
else()
  message(STATUS "No libOSMesa (Debian's libosmesa6; Mesa 25.1 removed it): the tests' osmesa runs (gl.osmesa, cli.osmesa...) are not registered")
endif()
if(SANDBOX_HAVE_EGL)
  list(APPEND SANDBOX_HEADLESS_BACKENDS egl)
endif()  # else: the top CMakeLists.txt said there is no EGL; no gl.egl, cli.egl...

# Test code is built for speed of building (its time goes into GL, not its own code): outside
# Debug builds -O1 and no debug information (half the compile time of -O2 -g), and one
# precompiled GoogleTest + GLM header, made once and shared. A header
# is only used with the macros it was made with: every target gets -pthread (_REENTRANT), which
# OpenEXR's flags give some of them.
set(SANDBOX_TEST_PCH <gtest/gtest.h> <glm/glm.hpp> <glm/gtc/matrix_transform.hpp>
    <functional> <map> <sstream> <string> <vector>)
add_library(sandbox_test_pch OBJECT "${CMAKE_CURRENT_SOURCE_DIR}/grading/test_pch.cpp")
target_link_libraries(sandbox_test_pch PRIVATE GTest::gtest glm::glm)
# The tests name only the fields of a settings struct that differ from its defaults
# ({256, 128} for a RenderSettings of that size): -Wextra's missing-field-initializers would
# flag each of them, so it alone is off here.
function(sandbox_fast_test_build target)
  target_compile_options(${target} PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O1 -g0> -pthread -Winvalid-pch
                                           -Wno-missing-field-initializers)
  if(target STREQUAL "sandbox_test_pch")
    target_precompile_headers(${target} PRIVATE ${SANDBOX_TEST_PCH})
  else()
    target_precompile_headers(${target} REUSE_FROM sandbox_test_pch)
  endif()
endfunction()
sandbox_fast_test_build(sandbox_test_pch)

function(sandbox_add_test_program name folder)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp")
  add_executable(${name} ${sources})
  sandbox_fast_test_build(${name})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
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

# The framework's own tests (a handout, ./sandbox handout, has none of them).
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/unit")
  sandbox_add_test_program(unit_tests unit)
  target_link_libraries(unit_tests PRIVATE PkgConfig::OPENEXR PkgConfig::STB)  # writes .exr and .hdr files to read
  add_test(NAME unit COMMAND unit_tests)

  sandbox_add_test_program(gl_tests gl)
  sandbox_add_backend_tests(gl gl_tests 300)

  sandbox_add_test_program(cli_tests cli)
  target_link_libraries(cli_tests PRIVATE PkgConfig::OPENEXR)  # writes .exr panoramas for lab 06
  target_include_directories(cli_tests PRIVATE "${CMAKE_SOURCE_DIR}/labs")
  get_property(lab_targets GLOBAL PROPERTY SANDBOX_LAB_TARGETS)
  add_dependencies(cli_tests ${lab_targets})
  sandbox_add_backend_tests(cli cli_tests 600)
endif()
get_property(lab_targets GLOBAL PROPERTY SANDBOX_LAB_TARGETS)

# The grader: the graded tests of every lab (graded/), the engine that runs them in child
# processes and writes the results (grading/), and every lab, linked in to render in-process.
# The result model and its writers are a library of their own, unit-tested without GL.
add_library(grading_results STATIC grading/registry.cpp grading/diagnosis.cpp grading/results.cpp
                                   grading/worker_protocol.cpp grading/function_plot.cpp grading/plot_svg.cpp
                                   grading/report_text.cpp grading/submission_text.cpp grading/renderer_note.cpp)
target_include_directories(grading_results PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/grading")
target_include_directories(grading_results PRIVATE "${CMAKE_SOURCE_DIR}/common")  # image/compare.h's tolerance
target_link_libraries(grading_results PUBLIC GTest::gtest glm::glm PRIVATE nlohmann_json::nlohmann_json)
sandbox_fast_test_build(grading_results)
if(TARGET unit_tests)
  target_link_libraries(unit_tests PRIVATE grading_results nlohmann_json::nlohmann_json)
endif()

# What the grader and its GL worker share: the harness, both ends of the worker, containment.
# The system-call filter needs libseccomp; without it student code runs with no filter, and
# the results' containment line says so (grading/syscall_filter_none.cpp).
sandbox_optional_module(SECCOMP libseccomp "libseccomp (Debian's libseccomp-dev): the grader's student code runs with no syscall filter (its containment line says so), and the tamper tests are not registered")
if(SANDBOX_HAVE_SECCOMP)
  set(syscall_filter_source grading/syscall_filter.cpp)
else()
  set(syscall_filter_source grading/syscall_filter_none.cpp)
endif()
add_library(grading_engine STATIC grading/harness.cpp grading/gl_worker.cpp grading/containment.cpp
            ${syscall_filter_source} grading/landlock.cpp grading/jail_cgroup.cpp)
target_include_directories(grading_engine PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/grading" "${CMAKE_SOURCE_DIR}/labs")
target_link_libraries(grading_engine PUBLIC grading_results sandbox_common GTest::gtest)
if(SANDBOX_HAVE_SECCOMP)
  target_link_libraries(grading_engine PRIVATE PkgConfig::SECCOMP)
endif()
sandbox_fast_test_build(grading_engine)

# The GL worker (grading/gl_worker.h) runs student shaders jailed: a program of its own with
# every lab and none of the graded tests.
add_executable(grader_gl_worker grading/worker_main.cpp)
target_link_libraries(grader_gl_worker PRIVATE grading_engine)

# The graded tests are compiled in batches of files (a unity build: each file's names are in a
# namespace of its own), which saves each batch parsing the same headers again.
set(SANDBOX_GRADED_BATCH 7)
file(GLOB hidden_graded_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/graded/*.cpp")
add_executable(grader grading/grader_main.cpp grading/student_cpp.cpp ${hidden_graded_sources})
set_source_files_properties(grading/grader_main.cpp grading/student_cpp.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_dependencies(grader grader_gl_worker)
# The folder decides a graded test's visibility (grading/registry.h): graded/public/ is built
# with GRADED_PUBLIC_TEST, as a library of its own. graded/probes/ holds the mains the grader
# builds with a student's C++ at grading time (grading/student_cpp.h), never part of the grader.
file(GLOB public_graded_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/graded/public/*.cpp")
add_library(graded_public OBJECT ${public_graded_sources})
target_compile_definitions(graded_public PRIVATE GRADED_PUBLIC_TEST)
foreach(target grader graded_public)
  sandbox_fast_test_build(${target})
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${SANDBOX_GRADED_BATCH})
  target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/graded")
  target_link_libraries(${target} PRIVATE grading_engine)
endforeach()
target_link_libraries(grader PRIVATE graded_public)
# The compiler and glm the grader builds a student's C++ with: the project's own. glm's
# directories that the compiler searches anyway are left out (-isystem /usr/include breaks
# the C++ library's #include_next).
get_target_property(grader_glm_includes glm::glm INTERFACE_INCLUDE_DIRECTORIES)
if(NOT grader_glm_includes)
  set(grader_glm_includes "")
endif()
list(REMOVE_ITEM grader_glm_includes ${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES})
list(JOIN grader_glm_includes "|" grader_glm_includes)  # a ';' would split the definition
# The probes, and the framework files they link, compiled once here: at grading time only the
# student's file is compiled, and linked with these objects (grading/student_cpp.cpp). Each
# probe includes its lab's header, so every lab folder is on the include path.
file(GLOB probe_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/graded/probes/*.cpp")
add_library(grading_probes OBJECT ${probe_sources} "${CMAKE_SOURCE_DIR}/common/texture/conventions.cpp")
file(GLOB probe_lab_dirs LIST_DIRECTORIES true "${CMAKE_SOURCE_DIR}/labs/[0-9][0-9]_*")
target_include_directories(grading_probes PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/graded/probes"
                                                  "${CMAKE_SOURCE_DIR}/common" ${probe_lab_dirs})
target_link_libraries(grading_probes PRIVATE glm::glm)
add_dependencies(grader grading_probes)
target_compile_definitions(grader PRIVATE
  SANDBOX_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  SANDBOX_GLM_INCLUDE_DIRS="${grader_glm_includes}"
  SANDBOX_PROBE_OBJECTS="$<JOIN:$<TARGET_OBJECTS:grading_probes>,|>")
# Both render every lab in-process: the grader the reference, the worker the student's.
foreach(lab IN LISTS lab_targets)
  target_link_libraries(grader PRIVATE lab_${lab})
  target_link_libraries(graded_public PRIVATE lab_${lab})
  target_link_libraries(grader_gl_worker PRIVATE lab_${lab})
endforeach()
# A handout has no reference C++: its GL worker renders the views with the student's own C++
# (the worker is jailed; the student checks their own work on their own machine). The
# instructor's worker, and the grader itself, never link student C++.
if(NOT EXISTS "${CMAKE_SOURCE_DIR}/labs/solutions")
  get_property(student_cpp_targets GLOBAL PROPERTY SANDBOX_STUDENT_CPP_TARGETS)
  foreach(target IN LISTS student_cpp_targets)
    target_link_libraries(grader_gl_worker PRIVATE ${target})
  endforeach()
endif()
set_target_properties(grader_gl_worker PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set_target_properties(grader PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# Every lab survives a second setup() (the window's panel re-runs it when a parameter
# changes): the same pictures, no GL objects piling up. Links every lab, as the grader does.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/resetup")
  sandbox_add_test_program(cli_resetup_tests resetup)
  target_include_directories(cli_resetup_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/gl")
  foreach(lab IN LISTS lab_targets)
    target_link_libraries(cli_resetup_tests PRIVATE lab_${lab})
  endforeach()
  sandbox_add_backend_tests(cli.resetup cli_resetup_tests 600)
endif()

# The window's panel under an Xvfb of its own, driven by xdotool (keys, clicks), pictures by ImageMagick.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/window" AND SANDBOX_HAVE_IMGUI)
  add_test(NAME cli.window_panel
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/window/check_panel.py" "${CMAKE_BINARY_DIR}/bin"
                   "${CMAKE_SOURCE_DIR}")
  set_tests_properties(cli.window_panel PROPERTIES TIMEOUT 600)
endif()

# ./sandbox bench --views in its smoke mode (one view, a few frames, its own Xvfb): the window
# benchmark runs and prints its table. What it measures is never asserted.
if(EXISTS "${CMAKE_SOURCE_DIR}/bench/run_bench.py")
  add_test(NAME bench.views_smoke
           COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/bench/run_bench.py" --build "${CMAKE_BINARY_DIR}" --views --smoke)
  set_tests_properties(bench.views_smoke PROPERTIES TIMEOUT 120)
endif()

# The grader's own proof that it can fail (solutions full marks, starters less, every
# mistake in tests/mistakes/ caught by name), under each headless back-end. Debian's python3
# has python3-jsonschema.
if(NOT EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/grading/check_grader.py")
  return()  # a handout: the grader and the public checks only
endif()
foreach(backend IN LISTS SANDBOX_HEADLESS_BACKENDS)
  add_test(NAME grading.${backend}
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/grading/check_grader.py"
                   --grader $<TARGET_FILE:grader> --root "${CMAKE_SOURCE_DIR}")
  set_tests_properties(grading.${backend} PROPERTIES ENVIRONMENT "SANDBOX_GL=${backend}" TIMEOUT 1800)
endforeach()

# A whole class (./sandbox grade-class, scripts/grade_class.py): a small generated class of every
# kind of submission (bench/make_class.py) graded in parallel, checked against what each one is,
# resumed, regraded where it changed; Gradescope's export; bad arguments.
add_test(NAME grade_class
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/class/check_grade_class.py"
                 --grader $<TARGET_FILE:grader>)
set_tests_properties(grade_class PROPERTIES TIMEOUT 900)

# The course platforms' packages (./sandbox autograder, scripts/autograder.py), each run as
# its platform runs it in a temporary layout: Gradescope's zip (setup.sh builds the grader from
# the zip's sources: minutes), PrairieLearn's entrypoint, Classroom's handout and workflow (its
# steps build the handout's grader: minutes). Debian's python3-jsonschema and python3-yaml.
add_test(NAME platforms
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/platforms/check_platforms.py"
                 --root "${CMAKE_SOURCE_DIR}" --build "${CMAKE_BINARY_DIR}")
set_tests_properties(platforms PROPERTIES TIMEOUT 3000)

# The mistakes themselves, without GL or the grader: every tests/mistakes/ .patch applies to the
# reference solutions and changes a student file, a corrupted one is refused, and
# ./sandbox mistake writes one out as a submission.
add_test(NAME mistakes
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/grading/check_mistakes.py"
                 --root "${CMAKE_SOURCE_DIR}")
set_tests_properties(mistakes PROPERTIES TIMEOUT 120)

# scripts/install-deps on each distribution it knows, with stand-ins for dpkg and apt (it
# changes nothing here): the one line a student without root is told, what Debian testing lacks.
add_test(NAME install_deps
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/install/check_install_deps.py"
                 --root "${CMAKE_SOURCE_DIR}")
set_tests_properties(install_deps PROPERTIES TIMEOUT 120)

# Finding a student's files in what they handed in (scripts/submission_files.py), hostile
# uploads included; no GL, no grader.
add_test(NAME submission_files
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/grading/check_submission_files.py"
                 --root "${CMAKE_SOURCE_DIR}")
set_tests_properties(submission_files PROPERTIES TIMEOUT 120)

# The student's loop in the terminal (scripts/student_loop.py): ./sandbox progress tells the
# labs apart, ./sandbox watch re-checks on save and moves on to the next lab.
add_test(NAME student_loop
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/student/check_student_loop.py"
                 --root "${CMAKE_SOURCE_DIR}" --build "${CMAKE_BINARY_DIR}")
set_tests_properties(student_loop PROPERTIES TIMEOUT 600)

# The handout (./sandbox handout): no line of a solution or oracle in it, it builds and runs,
# and its check of lab 01 fails the starter and passes a correct submission. It builds the
# handout from scratch, so it takes minutes.
add_test(NAME handout
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/handout/check_handout.py"
                 --root "${CMAKE_SOURCE_DIR}" --build "${CMAKE_BINARY_DIR}")
set_tests_properties(handout PROPERTIES TIMEOUT 3000)

# Every defence of the grader against a real attack (tests/tamper/README.md): hostile
# submissions that read the reference solutions, forge results.json, end the probe early,
# exhaust processes, memory or output, or reach the network must each cost only their own
# tests, under the containment chosen here and under the fallback without namespaces.
if(SANDBOX_HAVE_SECCOMP)  # the defences the filter is part of
  add_test(NAME tamper
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/tamper/run_tamper.py" --grader $<TARGET_FILE:grader>)
  add_test(NAME tamper.dropped-user
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/tamper/run_tamper.py" --grader $<TARGET_FILE:grader>)
  set_tests_properties(tamper tamper.dropped-user PROPERTIES TIMEOUT 1800 SKIP_RETURN_CODE 77)
  set_tests_properties(tamper.dropped-user PROPERTIES ENVIRONMENT "SANDBOX_CONTAINMENT=dropped-user")
  # Without Landlock (a kernel before 5.13, a container that denies it) the jail shares the
  # machine's writable folders: what it leaves there must be removed after each run.
  add_test(NAME tamper.no-landlock
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/tamper/run_tamper.py" --grader $<TARGET_FILE:grader>
                   --only 04_shading_frequency/shared_folders)
  set_tests_properties(tamper.no-landlock PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
                       ENVIRONMENT "SANDBOX_CONTAINMENT=dropped-user;SANDBOX_LANDLOCK=off")
endif()

# A grade never depends on the machine's load or on another grader: two graders at once (one
# with a /run of its own) beside CPU hogs, both full marks (tests/grading/check_load.py).
add_test(NAME grading.loaded
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/grading/check_load.py" --grader $<TARGET_FILE:grader>)
set_tests_properties(grading.loaded PROPERTIES TIMEOUT 1800 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
