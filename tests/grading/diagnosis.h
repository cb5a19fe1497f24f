#pragma once
// A public test's hidden diagnosis: the likely mistake behind its failure, named by a hidden file.
//
// A public graded test (tests/graded/public/, registry.h) ships in the handout, so it cannot
// name a student's likely mistake when that takes the oracle (the suspects of likely_mistake.h
// are wrong formulas next to the right one). Its hidden file may register, for the test's name,
// a function that gets what the test saw (its cases and the student's results, or whatever fits:
// a type of a public header that both files include) and returns the likely mistake in the
// lecture's words, or "" when it sees none. The public test asks for it and adds it to its
// message where the hidden test had its "Likely mistake: ..." line. The instructor's grader
// links both files, so its messages name the mistake; a handout has only the public file, no
// diagnosis is registered there, and its messages just lack that line.
//
//   // public/lab02_inputs.h: what the test saw (not in an anonymous namespace: both files
//   // must name the same type)
//   namespace lab02 { struct SpecularSeen { std::vector<SpecularInput> inputs; std::vector<glm::vec4> got; }; }
//
//   // public/lab02_specular.cpp
//   GRADED_TEST(Lab02, KsScalesHighlight, 6) {
//       ...
//       const std::string likely = grading::diagnosis(SpecularSeen{inputs, got});  // "" in a handout
//       if (!likely.empty()) failure << "\nLikely mistake: " << likely;
//   }
//
//   // lab02_specular.cpp (hidden)
//   GRADED_DIAGNOSIS(Lab02, KsScalesHighlight, lab02::SpecularSeen, seen) {
//       return likelySpecularMistake(seen.inputs, seen.got);
//   }
//
// A diagnosis is for a public test of that name only, one per test, and is asked for with
// the type it was registered with; anything else is a bug of the grader (std::logic_error, and
// the grader does not start: diagnosesWithoutPublicTest()).
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <typeinfo>
#include <vector>

namespace grading {

using ErasedDiagnosis = std::function<std::string(const void* seen)>;

// "Lab02.KsScalesHighlight", the type of what it sees, and the diagnosis.
bool registerDiagnosis(const std::string& test, const std::type_info& seen, ErasedDiagnosis diagnose);
// The diagnosis of `test` applied to `seen` (of type `type`); "" when the test has none.
std::string diagnose(const std::string& test, const std::type_info& type, const void* seen);
// The registered diagnoses whose name is not a public graded test's (registry.h).
std::vector<std::string> diagnosesWithoutPublicTest();

template <class Seen>
bool registerDiagnosis(const char* suite, const char* name, std::string (*diagnoseSeen)(const Seen&)) {
    return registerDiagnosis(std::string(suite) + "." + name, typeid(Seen),
                             [diagnoseSeen](const void* seen) { return diagnoseSeen(*static_cast<const Seen*>(seen)); });
}

// The running graded test's diagnosis of what it saw: its likely mistake, or "" (none found,
// or none registered, as in a handout).
template <class Seen>
std::string diagnosis(const Seen& seen) {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    if (!test) return "";
    return diagnose(std::string(test->test_suite_name()) + "." + test->name(), typeid(Seen), &seen);
}

}  // namespace grading

// In a hidden file: the diagnosis of the public test Suite.Name, a function body that gets
// `seen` (a const SeenType&) and returns the likely mistake or "".
#define GRADED_DIAGNOSIS(Suite, Name, SeenType, seen)                                                   \
    static std::string gradedDiagnosis_##Suite##_##Name(const SeenType& seen);                          \
    static const bool kGradedDiagnosis_##Suite##_##Name =                                               \
        ::grading::registerDiagnosis<SeenType>(#Suite, #Name, &gradedDiagnosis_##Suite##_##Name);      \
    static std::string gradedDiagnosis_##Suite##_##Name(const SeenType& seen)
