#pragma once
// The protocol between a probe (our main, built with a student's C++ file into a program of
// its own) and the grader's runStudentProgram (tests/grading/student_cpp.h):
//   argv[1]  the input file, argv[2] the output file;
//   the probe writes its answer to the output file, then the line kProbeEndLine, and exits 0;
//   an exception that escapes the student's function: kProbeThrewPrefix + what(), exit kProbeExitThrew;
//   input the probe cannot read (the grader's bug, not the student's): kProbeBadInputLine, exit
//   kProbeExitBadInput.
// A probe that dies or is killed leaves no end line: the grader reads that as a crash or a hang.
namespace probe {

inline constexpr int kProbeExitBadInput = 2;
inline constexpr int kProbeExitThrew = 3;
inline constexpr const char* kProbeEndLine = "end";
inline constexpr const char* kProbeThrewPrefix = "threw ";
inline constexpr const char* kProbeBadInputLine = "bad input";

}  // namespace probe
