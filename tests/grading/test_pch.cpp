// The test programs' precompiled header is built with this empty file (tests/CMakeLists.txt);
// it lives here because a handout, which builds the grader, has no tests/support/.
