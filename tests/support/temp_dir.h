#pragma once
// Why: every suite that writes files needs its own folder, apart from other tests and parallel runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace sandbox::testing {

// A fresh folder under the system temp folder, named after the running test and the
// process id (ctest runs a test binary once per GL back-end, possibly at the same time),
// removed at the end of the test.
class TempDir {
public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("sandbox-" + fileSafe(info->test_suite_name()) + "-" + fileSafe(info->name()) + "-" +
                 std::to_string(::getpid()));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ignored;  // never throw from a destructor
        std::filesystem::remove_all(path_, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::string str() const { return path_.string(); }
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }

    // Writes folder/relative (making its folders) and returns its absolute path.
    std::string write(const std::string& relative, const std::string& text) const {
        const std::filesystem::path file = path_ / relative;
        std::filesystem::create_directories(file.parent_path());
        std::ofstream out(file, std::ios::binary);
        out << text;
        out.close();
        if (!out) ADD_FAILURE() << "cannot write " << file.string();
        return file.string();
    }

private:
    // Parameterised tests have names like "Files/ObjMalformed": no '/' in one folder name.
    static std::string fileSafe(std::string name) {
        for (char& c : name)
            if (c == '/') c = '_';
        return name;
    }

    std::filesystem::path path_;
};

}  // namespace sandbox::testing
