#pragma once
// The window's reference and difference views. The reference is the solutions' picture (in
// the instructor's tree) or the image a handout ships; the difference is the grader's own
// comparison (image/compare.h, the options the graded image tests use) as its heat map,
// with the share of pixels that differ.
#include <string>

#include "framebuffer/framebuffer.h"
#include "image/compare.h"
#include "image/image.h"
#include "texture/texture.h"

namespace sandbox {

enum class Showing { Yours, Reference, Difference };
constexpr int kShowingCount = 3;
const char* showingName(Showing showing);  // "yours", "reference", "difference"
Showing nextShowing(Showing showing);      // the key's cycle: yours, reference, difference

// One comparison, as the grader makes it.
struct Difference {
    Image heatMap;      // black where a pixel matches; red to white where it differs
    int differing = 0;  // pixels
    int pixels = 0;
    double share() const { return pixels ? double(differing) / double(pixels) : 0.0; }
    std::string describe() const;  // "2.4% of the pixels differ (3 071 of 129 600)"
};
Difference differenceOf(const Image& reference, const Image& yours);

// A picture drawn over the window, scaled to fit and centred on a grey ground.
class ImageOverlay {
public:
    void show(const Image& image);  // uploads it
    void clear() { texture_ = Texture2D(); }
    bool empty() const { return texture_.id() == 0; }
    // Into framebuffer 0 of windowWidth x windowHeight, right of its `left` pixels (a panel).
    void draw(int windowWidth, int windowHeight, int left = 0) const;

private:
    Texture2D texture_;
    FramebufferName framebuffer_;
};

}  // namespace sandbox
