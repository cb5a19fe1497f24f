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
    for (const std::string bad : {std::string("kind x\n"), std::string(" 3\nabc"), std::string("kind -1\n"),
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
