#pragma once
// The one command line every lab shares (see usage()).
#include <string>
#include <vector>

#include "context/context.h"

namespace sandbox {

struct Options {
    static constexpr int kDefaultSize = 512;

    bool headless = false;
    std::string out;      // --out FILE.png: one view
    std::string outDir;   // --out-dir DIR: every view as DIR/<view>.png
    int width = kDefaultSize, height = kDefaultSize;
    int frames = 0;       // 0: headless renders 1 frame, a window runs until closed
    Backend backend = Backend::Auto;
    bool solution = false;
    std::string shadersDir;
    std::string view;
    bool listViews = false;
    std::vector<std::string> sets;  // name=value, checked against the lab's Params
    bool panel = true;    // window: show the panel (--no-panel starts with it hidden)
    bool check = true;    // window: run the lab's public check in the background (--no-check)
    bool info = false;
    bool help = false;
};

// Parses argv[1..]; throws UsageError naming the bad argument. $SANDBOX_GL gives the
// back-end when --gl is absent.
Options parseOptions(int argc, const char* const* argv);
std::string usage(const std::string& program);

// Puts --solution's and --shaders' folders on the shader search path (core/paths.h); throws
// UsageError when the folder is missing (a handout has no solutions).
void configureShaderPaths(const Options& options);

// "WxH" with both sides positive; throws UsageError naming the argument.
void parseSize(const std::string& text, int& width, int& height);

}  // namespace sandbox
