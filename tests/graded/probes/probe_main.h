#pragma once
// The part every probe main shares (see probe_protocol.h): the student's own printing goes
// to /dev/null, memory is limited, the files are opened, an exception is reported, the end
// line is written. A probe's main is then
//   int main(int argc, char** argv) {
//       return probe::runProbe(argc, argv, [](std::FILE* in, std::FILE* out) { ...; return true; });
//   }
// where the function reads the input (false: it cannot), calls the student and writes the answer.
#include <sys/resource.h>

#include <cstdio>
#include <exception>

#include "probe_protocol.h"

namespace probe {

// Generous for any lab's meshes and panoramas; a runaway allocation becomes std::bad_alloc, below
// the memory the jail's cgroup allows all its processes (containment.h), not a kill at that limit.
inline constexpr rlim_t kProbeAddressSpaceBytes = rlim_t(1) << 30;

template <class Body>
int runProbe(int argc, char** argv, Body body) {
    if (argc != 3) return kProbeExitBadInput;
    // The student's debugging output must not fill the grader's pipes.
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) return kProbeExitBadInput;
    const rlimit memory{kProbeAddressSpaceBytes, kProbeAddressSpaceBytes};
    setrlimit(RLIMIT_AS, &memory);
    std::FILE* in = std::fopen(argv[1], "r");
    std::FILE* out = std::fopen(argv[2], "w");
    if (!in || !out) return kProbeExitBadInput;
    try {
        if (!body(in, out)) {
            std::fprintf(out, "%s\n", kProbeBadInputLine);
            std::fflush(out);
            return kProbeExitBadInput;
        }
    } catch (const std::exception& e) {
        std::fprintf(out, "%s%s\n", kProbeThrewPrefix, e.what());
        std::fflush(out);
        return kProbeExitThrew;
    } catch (...) {
        std::fprintf(out, "%ssomething that is not a std::exception\n", kProbeThrewPrefix);
        std::fflush(out);
        return kProbeExitThrew;
    }
    std::fprintf(out, "%s\n", kProbeEndLine);
    std::fclose(out);
    std::fclose(in);
    return 0;
}

}  // namespace probe
