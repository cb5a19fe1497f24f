// The grader built without libseccomp (tests/CMakeLists.txt): no allow-list of system calls.
// Student code is still contained by everything else of its level (containment.h), and the
// containment line of the results says that the filter is absent.
#include "syscall_filter.h"

namespace grading {

const std::vector<sock_filter>& syscallFilter() {
    static const std::vector<sock_filter> none;
    return none;
}

bool syscallFilterBuiltIn() { return false; }

}  // namespace grading
