#include "app/options.h"

#include <cstdlib>

#include "core/error.h"
#include "core/paths.h"

namespace sandbox {

void parseSize(const std::string& text, int& width, int& height) {
    constexpr size_t kMaxDigits = 9;  // keeps the value inside int; the GL limit is checked later
    const std::string arg = "--size " + text;
    const std::string expected = arg + ": expected WIDTHxHEIGHT in pixels, e.g. 512x512";
    const size_t x = text.find('x');
    if (x == std::string::npos) throw UsageError(expected);
    auto side = [&](const std::string& s) {
        if (!s.empty() && s[0] == '-') throw UsageError(arg + ": width and height must be at least 1");
        if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) throw UsageError(expected);
        if (s.size() > kMaxDigits) throw UsageError(arg + ": " + s + " pixels is too large");
        const int v = std::stoi(s);
        if (v < 1) throw UsageError(arg + ": width and height must be at least 1");
        return v;
    };
    width = side(text.substr(0, x));
    height = side(text.substr(x + 1));
}

Options parseOptions(int argc, const char* const* argv) {
    Options o;
    if (const char* env = std::getenv("SANDBOX_GL"); env && *env) o.backend = parseBackend(env);
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw UsageError(a + ": needs a value (see --help)");
            return argv[++i];
        };
        if (a == "--headless") o.headless = true;
        else if (a == "--out") o.out = value();
        else if (a == "--out-dir") o.outDir = value();
        else if (a == "--size") parseSize(value(), o.width, o.height);
        else if (a == "--frames") {
            const std::string v = value();
            size_t used = 0;
            int n = 0;
            try {
                n = std::stoi(v, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != v.size() || n < 1) throw UsageError("--frames " + v + ": expected a whole number >= 1");
            o.frames = n;
        } else if (a == "--gl") o.backend = parseBackend(value());
        else if (a == "--solution") o.solution = true;
        else if (a == "--shaders") o.shadersDir = value();
        else if (a == "--view") o.view = value();
        else if (a == "--list-views") o.listViews = true;
        else if (a == "--set") o.sets.push_back(value());
        else if (a == "--no-panel") o.panel = false;
        else if (a == "--no-check") o.check = false;
        else if (a == "--info") o.info = true;
        else if (a == "--help" || a == "-h") o.help = true;
        else throw UsageError(a + ": unknown option (see --help)");
    }
    if (!o.out.empty() && !o.outDir.empty()) throw UsageError("--out and --out-dir: give one or the other");
    if (!o.out.empty() && o.out.size() < 4) throw UsageError("--out " + o.out + ": expected a .png file name");
    if (!o.out.empty() && o.out.substr(o.out.size() - 4) != ".png")
        throw UsageError("--out " + o.out + ": expected a .png file name");
    return o;
}

void configureShaderPaths(const Options& o) {
    std::vector<std::string> overlays;
    if (o.solution && !isDirectory(sourceRoot() + "/shaders/solutions"))
        throw UsageError("--solution: the reference solutions are not in this handout (shaders/solutions/ is "
                         "missing); compare your work with the reference images: ./sandbox check N");
    if (o.solution) overlays.push_back(sourceRoot() + "/shaders/solutions");
    if (!o.shadersDir.empty()) {
        if (!isDirectory(o.shadersDir)) throw UsageError("--shaders " + o.shadersDir + ": no such folder");
        overlays.push_back(o.shadersDir);
    }
    setShaderOverlays(overlays);
}

std::string usage(const std::string& program) {
    return "usage: " + program + R"( [options]
  --headless          render without a window (default when there is no display)
  --out FILE.png      write one view (the --view, or the first) to FILE.png
  --out-dir DIR       write every view as DIR/<view>.png (default out/<lab>/)
  --size WxH          render size in pixels (default 512x512)
  --frames N          headless: render N frames; window: close after N frames
  --gl BACKEND        auto | glfw | egl | osmesa (or $SANDBOX_GL; default auto)
  --solution          use the reference solutions (shaders/solutions/)
  --shaders DIR       look for shaders in DIR first (e.g. a submission's shaders/)
  --view NAME         render only this view
  --list-views        list the views and exit
  --set NAME=VALUE    set a lab parameter (see below)
  --no-panel          window: start with the panel hidden (H shows it)
  --no-check          window: do not run the lab's public check on start and save
  --info              print GL_VERSION, GL_RENDERER and the back-end, then exit
  --help              this text
Window keys: drag to orbit, scroll to zoom, 1-9 switch views, R reload shaders,
right-drag turn the light, S save a screenshot, H hide/show the panel, Y show yours /
the reference / the difference, C reset the camera, Esc quit. The panel sets the
parameters (--set) and shows shader errors.
Exit codes: 0 ok, 2 bad usage, 3 shader error, 4 no GL context.
)";
}

}  // namespace sandbox
