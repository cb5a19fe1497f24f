// The shared command line and --set parameters: each bad input is a UsageError naming it.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "app/options.h"
#include "app/params.h"
#include "core/error.h"
#include "thrown_message.h"

using namespace sandbox;

namespace {

Options parse(std::initializer_list<const char*> args) {
    std::vector<const char*> argv = {"lab"};
    argv.insert(argv.end(), args);
    return parseOptions(int(argv.size()), argv.data());
}

// Fails unless `expr` throws a UsageError whose message contains `text` (none thrown: "").
#define EXPECT_USAGE_ERROR_MENTIONS(expr, text)                                                          \
    EXPECT_NE(sandbox::testing::thrownMessage<UsageError>([&] { expr; }).find(text), std::string::npos) \
        << sandbox::testing::thrownMessage<UsageError>([&] { expr; })

}  // namespace

TEST(Options, DefaultsAndEveryOption) {
    Options d = parse({});
    EXPECT_EQ(d.width, Options::kDefaultSize);
    EXPECT_FALSE(d.headless);
    Options o = parse({"--headless", "--out-dir", "d", "--size", "640x360", "--frames", "3", "--gl", "osmesa",
                       "--solution", "--shaders", "s", "--view", "v", "--list-views", "--set", "a=1", "--info"});
    EXPECT_TRUE(o.headless);
    EXPECT_EQ(o.outDir, "d");
    EXPECT_EQ(o.width, 640);
    EXPECT_EQ(o.height, 360);
    EXPECT_EQ(o.frames, 3);
    EXPECT_EQ(o.backend, Backend::OSMesa);
    EXPECT_TRUE(o.solution && o.listViews && o.info);
    EXPECT_EQ(o.shadersDir, "s");
    EXPECT_EQ(o.view, "v");
    ASSERT_EQ(o.sets.size(), 1u);
    EXPECT_EQ(o.sets[0], "a=1");
}

TEST(Options, BadInputNamesTheArgument) {
    EXPECT_USAGE_ERROR_MENTIONS(parse({"--bogus"}), "--bogus: unknown option");
    EXPECT_USAGE_ERROR_MENTIONS(parse({"--size", "0x100"}), "--size 0x100");
    EXPECT_USAGE_ERROR_MENTIONS(parse({"--size", "-5x100"}), "at least 1");
    EXPECT_USAGE_ERROR_MENTIONS(parse({"--size", "abc"}), "--size abc: expected WIDTHxHEIGHT");
    EXPECT_USAGE_ERROR_MENTIONS(parse({"--size", "12x"}), "--size 12x");
    EXPECT_USAGE_ERROR_MENTIONS(parse({"--size", "99999999999x4"}), "too large");
    EXPECT_USAGE_ERROR_MENTIONS(parse({"--gl", "vulkan"}), "--gl vulkan: unknown back-end");
    EXPECT_USAGE_ERROR_MENTIONS(parse({"--frames", "0"}), "--frames 0");
    EXPECT_USAGE_ERROR_MENTIONS(parse({"--frames", "2.5"}), "--frames 2.5");
    EXPECT_USAGE_ERROR_MENTIONS(parse({"--out"}), "--out: needs a value");
    EXPECT_USAGE_ERROR_MENTIONS(parse({"--out", "a.jpg"}), "--out a.jpg: expected a .png");
    EXPECT_USAGE_ERROR_MENTIONS(parse({"--out", "a.png", "--out-dir", "d"}), "one or the other");
}

TEST(Params, TypedValuesAndDefaults) {
    Params p;
    p.declare("kd", glm::vec3(0.5f), "diffuse coefficient");
    p.declare("p", 150.0f, "exponent");
    p.declare("n", 4, "count");
    p.declare("on", true, "switch");
    EXPECT_EQ(p.getVec3("kd"), glm::vec3(0.5f));
    p.set("kd=0.1,0.2,0.3");
    p.set("p=200");
    p.set("n=7");
    p.set("on=false");
    EXPECT_EQ(p.getVec3("kd"), glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_FLOAT_EQ(p.getFloat("p"), 200.0f);
    EXPECT_EQ(p.getInt("n"), 7);
    EXPECT_FALSE(p.getBool("on"));
    p.set("kd=0.25");
    EXPECT_EQ(p.getVec3("kd"), glm::vec3(0.25f));
}

TEST(Params, TextValuesKeepEveryCharacter) {
    Params p;
    p.declare("texture", std::string("earth"), "image file");
    EXPECT_EQ(p.getString("texture"), "earth");
    p.set("texture=/tmp/a=b, c.png");
    EXPECT_EQ(p.getString("texture"), "/tmp/a=b, c.png");
    p.set("texture=");
    EXPECT_EQ(p.getString("texture"), "");
    EXPECT_NE(p.describe().find("texture =   (text) image file"), std::string::npos) << p.describe();
}

TEST(Params, BadAssignmentsNameTheArgument) {
    Params p;
    p.declare("kd", glm::vec3(0.5f), "diffuse coefficient");
    p.declare("p", 150.0f, "exponent");
    p.declare("n", 4, "count");
    EXPECT_USAGE_ERROR_MENTIONS(p.set("ks=1"), "unknown parameter 'ks' (this lab has: kd, p, n)");
    EXPECT_USAGE_ERROR_MENTIONS(p.set("p=abc"), "--set p=abc: 'abc' is not a number");
    EXPECT_USAGE_ERROR_MENTIONS(p.set("p=nan"), "not a number");
    EXPECT_USAGE_ERROR_MENTIONS(p.set("n=1.5"), "not a whole number");
    EXPECT_USAGE_ERROR_MENTIONS(p.set("kd=1,2"), "--set kd=1,2");
    EXPECT_USAGE_ERROR_MENTIONS(p.set("kd"), "expected name=value");
    EXPECT_FLOAT_EQ(p.getFloat("p"), 150.0f);  // a rejected value leaves the old one
}

TEST(Params, WhatThePanelShows) {
    Params p;
    p.declare("kd", glm::vec3(0.5f), "diffuse coefficient");
    p.declare("p", 150.0f, "exponent", Params::Range{1.0f, 500.0f});
    p.declare("I", 20.0f, "intensity");
    p.declare("offset", -0.1f, "a shift");
    p.declare("n", 4, "count");
    p.declare("light", glm::vec3(-2.5f, 3.0f, 4.0f), "the light's position");
    p.declare("Ia", glm::vec3(0.2f), "ambient light per RGB channel");
    EXPECT_EQ(p.names(), (std::vector<std::string>{"kd", "p", "I", "offset", "n", "light", "Ia"}));
    // The declared range, else [0, max(1, 4d)] ([-s, s] for negative defaults and vec3s).
    EXPECT_FLOAT_EQ(p.range("p").min, 1.0f);
    EXPECT_FLOAT_EQ(p.range("p").max, 500.0f);
    EXPECT_FLOAT_EQ(p.range("I").min, 0.0f);
    EXPECT_FLOAT_EQ(p.range("I").max, 80.0f);
    EXPECT_FLOAT_EQ(p.range("offset").min, -1.0f);
    EXPECT_FLOAT_EQ(p.range("offset").max, 1.0f);
    EXPECT_FLOAT_EQ(p.range("n").max, 16.0f);
    EXPECT_FLOAT_EQ(p.range("light").min, -16.0f);
    EXPECT_TRUE(p.isColour("kd"));
    EXPECT_TRUE(p.isColour("Ia"));
    EXPECT_FALSE(p.isColour("light"));
    EXPECT_FALSE(p.isColour("p"));

    p.setValue("I", 5.0f);
    EXPECT_FLOAT_EQ(p.getFloat("I"), 5.0f);
    EXPECT_EQ(std::get<float>(p.defaultValue("I")), 20.0f);
    EXPECT_EQ(p.description("I"), "intensity");
    EXPECT_THROW(p.setValue("I", 5), std::logic_error);  // an int for a float
    EXPECT_THROW(p.setValue("nope", 1.0f), std::logic_error);
}
