#pragma once
// One headless GL context per test binary, from the back-end in $SANDBOX_GL (default egl).
// ctest runs gl_tests once per headless back-end.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "context/context.h"
#include "gl/gl.h"

namespace sandbox::testing {

inline Backend testBackend() {
    const char* env = std::getenv("SANDBOX_GL");
    return parseBackend(env && *env ? env : "egl");
}

inline Context& testContext() {
    static std::unique_ptr<Context> context = [] {
        ContextOptions options;
        options.backend = testBackend();
        options.width = 64;
        options.height = 64;
        options.visible = false;
        return createContext(options);
    }();
    return *context;
}

class GLTest : public ::testing::Test {
protected:
    void SetUp() override { testContext(); }
};

}  // namespace sandbox::testing
