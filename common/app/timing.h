#pragma once
// SANDBOX_TIMINGS=1 makes a run print its phases on stderr ("timing NAME MS"), for
// ./sandbox bench: a headless run and the window share these.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

namespace sandbox::timing {

using Clock = std::chrono::steady_clock;

inline double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

inline bool wanted() {
    const char* env = std::getenv("SANDBOX_TIMINGS");
    return env && std::string(env) == "1";
}

inline double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace sandbox::timing
