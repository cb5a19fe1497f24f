#pragma once
// A lab's student C++, compiled and run safely. The grader never links a student's C++ (one
// that does not build would break the grader, one that crashes would take it down): a graded
// test builds the student's file together with a probe main of ours (tests/graded/probes/)
// into a program of its own, runs that program in a child process under a time limit on an
// input file, and reads its output file. A compile error, a missing file, a crash, a hang or
// an exception is a result with a message, never an exception of the grader.
// Both the compiler and the program run jailed (containment.h) in a folder that holds copies
// of the student's file, the lab's headers and the probe, nothing else of the project; an
// #include in the student's file names a header of the lab's folder ("...") or of the system
// and glm (<...>), never a path that leaves them. Once a program has timed out, its later
// runs fail at once ("timed out earlier"), so a hang costs its lab the time limit once.
//
//   const grading::StudentProgram kProgram{4, "04_shading_frequency", "vertex_normals.cpp",
//                                          "tests/graded/probes/vertex_normals_probe.cpp"};
//   static const bool kBuilt = grading::buildBeforeTests(kProgram);
//   ...
//   const grading::StudentBuild& build = grading::compileStudentProgram(kProgram);
//   if (!build.built) FAIL() << build.messages;
//   const grading::StudentRun run = grading::runStudentProgram(build, inputText);
//   if (!run.failure.empty()) FAIL() << "your function " << run.failure;
//   ... parse run.output ...
#include <string>
#include <vector>

namespace grading {

// What to build: one student C++ file of a lab and the probe main that calls it.
struct StudentProgram {
    int lab = 0;              // 4: built before the tests when this is the lab under test
    std::string labFolder;    // "04_shading_frequency"
    std::string studentFile;  // "vertex_normals.cpp", in labs/<labFolder>/
    std::string probe;        // root-relative: "tests/graded/probes/vertex_normals_probe.cpp"
    // Framework files the lab's headers include, root-relative ("common/texture/conventions.h"),
    // none of them needing GL: copied with their path below common/, which is on the include
    // path; the .cpp among them are compiled with the program.
    std::vector<std::string> framework = {};
};

// The student's file, by config(): <submission>/labs/<lab>/<file> with --submission,
// labs/solutions/<lab>/<file> with --solution, the working tree's labs/<lab>/<file> otherwise.
struct StudentFile {
    std::string path;     // on disk
    std::string shownAs;  // in messages: root-relative in the repository, the full path in a submission
};
StudentFile studentCppFile(const StudentProgram& program);

struct StudentBuild {
    bool built = false;
    std::string executable;  // when built
    // When not built: "your <file> does not compile:" and the compiler's messages (file:line,
    // the file named as in StudentFile::shownAs), or why it could not be compiled.
    std::string messages;
};
// Builds the program once per process (later calls return the cached build): the compiler
// CMake uses, -std=c++17 -O1, the lab's headers and glm on the include path, in a jailed
// scratch folder, within a time limit.
const StudentBuild& compileStudentProgram(const StudentProgram& program);

// Registers a GoogleTest environment that builds the program in this process before its first
// test, when program.lab is the lab under test, so that the build's time is not taken from
// the first test's time limit. Returns true, for a static initialiser.
bool buildBeforeTests(const StudentProgram& program);

struct StudentRun {
    std::string output;   // the probe's output file, without its end line
    // Empty when the probe finished; otherwise what happened, to follow "your function ...":
    // "crashed (signal 11)", "timed out after 2.5 s", "threw an exception: vector::_M_range_check...",
    // "stopped the program (exit code 1)", "stopped the program before returning".
    std::string failure;
};
// Runs a built program on `input` (written to a file: argv[1]; the output file is argv[2]),
// jailed, within secondsForStudentCode() (harness.h). Throws std::logic_error only when the
// probe could not read its input (a bug of the grader, not of the student).
StudentRun runStudentProgram(const StudentBuild& build, const std::string& input);

}  // namespace grading
