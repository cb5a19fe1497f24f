// The grader's GL worker, a program of its own (gl_worker.h): it holds the framework, the labs
// and the harness, and none of the graded tests or their oracles, since it runs student code.
//   grader_gl_worker TREE    answers the grader's requests on stdin until it closes
#include <exception>
#include <iostream>
#include <string>

#include "gl_worker.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: grader_gl_worker TREE (the grader starts it, jailed)\n";
        return 2;
    }
    try {
        return grading::runGlWorker(argv[1]);
    } catch (const std::exception& e) {
        std::cerr << "grader_gl_worker: " << e.what() << "\n";
        return 1;
    }
}
