#include <gtest/gtest.h>

#include "context/context.h"
#include "core/error.h"

using namespace sandbox;

TEST(BackendNames, ParseEveryName) {
    EXPECT_EQ(parseBackend("auto"), Backend::Auto);
    EXPECT_EQ(parseBackend("glfw"), Backend::Glfw);
    EXPECT_EQ(parseBackend("egl"), Backend::Egl);
    EXPECT_EQ(parseBackend("osmesa"), Backend::OSMesa);
    for (Backend b : {Backend::Auto, Backend::Glfw, Backend::Egl, Backend::OSMesa})
        EXPECT_EQ(parseBackend(backendName(b)), b);
}

TEST(BackendNames, UnknownNameIsUsageErrorNamingIt) {
    try {
        parseBackend("vulkan");
        FAIL() << "no error";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("vulkan"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("osmesa"), std::string::npos);
        EXPECT_EQ(e.code(), ExitCode::Usage);
    }
}
