// The grader reads its GL worker's messages with limits: whole messages in any chunking, and a
// malformed or oversized one is a ProtocolError, never a crash or a huge allocation.
#include <gtest/gtest.h>

#include "worker_protocol.h"

using namespace grading;

TEST(WorkerProtocol, RoundTripInAnyChunks) {
    const Message sent{{{"kind", "values"}, {"values", packFloats({glm::vec4(1, -2, 3.5f, 0)})}, {"empty", ""}}};
    const std::string bytes = encode(sent) + encode(Message{{{"kind", "ready"}}});
    MessageReader reader;
    std::vector<Message> got;
    for (char c : bytes) {  // one byte at a time: the hardest chunking
        reader.feed(&c, 1);
        while (auto m = reader.next()) got.push_back(*m);
    }
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[0].fields, sent.fields);
    EXPECT_EQ(unpackFloats(got[0].at("values")).at(0), glm::vec4(1, -2, 3.5f, 0));
    EXPECT_EQ(got[1].at("kind"), "ready");
    EXPECT_THROW(got[1].at("values"), ProtocolError);
}

TEST(WorkerProtocol, MalformedInputIsAnError) {
    for (const std::string& bad : {std::string("kind x\n"), std::string(" 3\nabc"), std::string("kind -1\n"),
                                  std::string("kind 99999999999999\n"), std::string(100, 'a')}) {
        MessageReader reader;
        reader.feed(bad.data(), bad.size());
        EXPECT_THROW(reader.next(), ProtocolError) << bad.substr(0, 30);
    }
}

TEST(WorkerProtocol, OversizedFieldIsRefusedBeforeItArrives) {
    MessageReader reader;
    const std::string header = "pixels " + std::to_string(kMaxFieldBytes + 1) + "\n";
    reader.feed(header.data(), header.size());
    EXPECT_THROW(reader.next(), ProtocolError);
}

TEST(WorkerProtocol, CountsAndFloats) {
    EXPECT_EQ(parseCount("512", "width"), 512);
    EXPECT_THROW(parseCount("-1", "width"), ProtocolError);
    EXPECT_THROW(parseCount("1e3", "width"), ProtocolError);
    EXPECT_THROW(unpackFloats(std::string(5, '\0')), ProtocolError);
    EXPECT_EQ(splitLines("a\n\nb\n"), (std::vector<std::string>{"a", "b"}));
}

// A test texture of a GLSL body (harness.h's GpuTexture) crosses to the worker whole, odd sizes
// included, and a request whose textures do not add up is refused, not read past its end.
namespace {
constexpr std::size_t kRgba = 4;  // bytes per RGBA8 texel
TextureField texture(const std::string& sampler, int width, int height, bool linear,
                     TextureShape shape = TextureShape::Plane) {
    TextureField t{sampler, width, height, linear, shape, ""};
    t.rgba.resize(std::size_t(width) * std::size_t(height) * kRgba * std::size_t(t.layers()));
    for (std::size_t i = 0; i < t.rgba.size(); ++i) t.rgba[i] = char(i * 7 + width);  // not all alike
    return t;
}
Message through(const Message& m) {
    const std::string bytes = encode(m);
    MessageReader reader;
    reader.feed(bytes.data(), bytes.size());
    return reader.next().value();
}
}  // namespace

TEST(WorkerProtocol, TexturesRoundTrip) {
    const std::vector<TextureField> sent = {texture("uImage", 5, 3, false), texture("uOther_2", 7, 9, true),
                                            texture("u1", 1, 1, true), texture("uCube", 3, 3, false, TextureShape::Cube),
                                            texture("uFaces", 2, 2, true, TextureShape::FaceArray)};
    Message m{{{"kind", "evaluate"}}};
    putTextures(m, sent);
    const std::vector<TextureField> got = takeTextures(through(m));
    ASSERT_EQ(got.size(), sent.size());
    for (std::size_t i = 0; i < sent.size(); ++i) EXPECT_TRUE(got[i] == sent[i]) << sent[i].sampler;
    EXPECT_EQ(got[3].rgba.size(), 6 * 3 * 3 * kRgba);  // a cube's six faces, all of them
    EXPECT_TRUE(takeTextures(through(Message{{{"kind", "evaluate"}}})).empty());  // none: an older request
}

TEST(WorkerProtocol, MalformedTexturesAreAnError) {
    const auto withTextures = [](const std::string& lines, std::size_t texels) {
        return Message{{{"textures", lines}, {"texels", std::string(texels, 'x')}}};
    };
    const std::size_t five_by_three = 5 * 3 * kRgba;
    EXPECT_EQ(takeTextures(withTextures("uImage 5 3 nearest\n", five_by_three)).size(), 1u);  // the well-formed ones
    EXPECT_EQ(takeTextures(withTextures("uCube 3 3 nearest cube\n", 6 * 3 * 3 * kRgba)).at(0).shape, TextureShape::Cube);
    EXPECT_EQ(takeTextures(withTextures("uF 3 3 linear faces\n", 6 * 3 * 3 * kRgba)).at(0).shape,
              TextureShape::FaceArray);
    for (const Message& bad : {
             withTextures("uImage 5 3 nearest\n", five_by_three - 1),      // too few texels
             withTextures("uImage 5 3 nearest\n", five_by_three + 1),      // too many
             withTextures("uImage 5 3 mipmap\n", five_by_three),           // a filter the harness has not
             withTextures("uImage 0 3 nearest\n", 0),                      // no texels
             withTextures("uImage -5 3 nearest\n", five_by_three),         // a negative size
             withTextures("uImage 5000 1 nearest\n", 5000 * kRgba),        // larger than kMaxTextureSide
             withTextures("2image 5 3 nearest\n", five_by_three),          // not a GLSL name
             withTextures("gl_Image 5 3 nearest\n", five_by_three),        // GLSL's own
             withTextures("u;x 5 3 nearest\n", five_by_three),             // code in a name
             withTextures("uImage 5 3\n", five_by_three),                  // a field short
             withTextures("uImage 5 3 nearest x\n", five_by_three),        // one too many
             withTextures("uImage 5 3 nearest\nuImage 5 3 nearest\n", 2 * five_by_three),  // one name twice
             Message{{{"textures", "uImage 5 3 nearest\n"}}},               // no texels field
             withTextures("uCube 3 3 nearest cube\n", 3 * 3 * kRgba),       // one face, not six
             withTextures("uCube 3 3 nearest cube\n", 6 * 3 * 3 * kRgba + 1),  // more than six
             withTextures("uCube 3 2 nearest cube\n", 6 * 3 * 2 * kRgba),   // faces not square
             withTextures("uCube 3 2 nearest faces\n", 6 * 3 * 2 * kRgba),  // ... nor a face array's
             withTextures("uCube 3 3 nearest sphere\n", 6 * 3 * 3 * kRgba), // a shape the harness has not
             withTextures("uCube 3 3 nearest cube x\n", 6 * 3 * 3 * kRgba), // one too many
         })
        EXPECT_THROW(takeTextures(bad), ProtocolError) << (bad.has("textures") ? bad.at("textures") : "");
    std::string many;
    for (std::size_t i = 0; i <= kMaxTextures; ++i) many += "u" + std::to_string(i) + " 1 1 linear\n";
    EXPECT_THROW(takeTextures(withTextures(many, (kMaxTextures + 1) * kRgba)), ProtocolError);
    EXPECT_TRUE(isGlslIdentifier("uImage"));
    EXPECT_FALSE(isGlslIdentifier(""));
}
