// The driver script's own bad input: an unknown lab gets the list of labs and exit 2
// (checked before anything is installed or built, so it is cheap to test).
#include <gtest/gtest.h>

#include "core/paths.h"
#include "process/process.h"

using namespace sandbox;

TEST(SandboxScript, UnknownLabListsTheLabsAndExits2) {
    const ProcessResult r = runProcess({sourceRoot() + "/sandbox", "run", "99_nosuch"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("unknown lab '99_nosuch'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("00_hello"), std::string::npos) << "the list of labs: " << r.err;
    EXPECT_NE(r.err.find("01_diffuse"), std::string::npos) << r.err;
}

TEST(SandboxScript, UnknownCommandExits2) {
    const ProcessResult r = runProcess({sourceRoot() + "/sandbox", "frobnicate"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
}
