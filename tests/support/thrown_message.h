#pragma once
// Why: tests check the message of an expected error, not only that one was thrown.
#include <string>
#include <utility>

namespace sandbox::testing {

// The what() of the `Expected` that `action` throws, or "" when it throws nothing. Any
// other exception goes on to GoogleTest, which fails the test.
template <typename Expected, typename Action>
std::string thrownMessage(Action&& action) {
    try {
        std::forward<Action>(action)();
    } catch (const Expected& e) {
        return e.what();
    }
    return "";
}

}  // namespace sandbox::testing
