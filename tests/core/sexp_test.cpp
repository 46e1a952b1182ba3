// Unit tests of the S-expression reader (core/sexp.hpp): structure, every error kind with its
// byte offset, the depth limit, NUL termination and the number rules.
#include "core/sexp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace fuzzball::core {
namespace {

SexpDocument parseOk(std::string_view text) {
    auto r = SexpDocument::parse(text);
    EXPECT_TRUE(r) << r.error().describe();
    return std::move(r).value();
}

Error parseErr(std::string_view text) {
    auto r = SexpDocument::parse(text);
    EXPECT_FALSE(r) << "parsed: " << text;
    return r ? Error{} : r.error();
}

TEST(Sexp, StructureOfASeeMessage) {
    const std::string text = R"((see 7 ((f c) 0.5 -30 0 0) ((p "TeamB" 1 goalie) 20.5 -30)))";
    const auto doc = parseOk(text);
    ASSERT_EQ(doc.roots().size(), 1u);
    const Sexp see = doc.roots()[0];
    EXPECT_TRUE(see.isList());
    EXPECT_EQ(see.head(), "see");
    EXPECT_EQ(see.size(), 4u);
    EXPECT_EQ(see.offset(), 0u);
    EXPECT_EQ(see.source(), text);
    EXPECT_EQ(see[1].toInt().value(), 7);
    const Sexp flag = see[2];
    EXPECT_EQ(flag.offset(), text.find("((f c)"));
    EXPECT_EQ(flag[0].head(), "f");
    EXPECT_EQ(flag[0][1].text(), "c");
    EXPECT_DOUBLE_EQ(flag[1].toDouble().value(), 0.5);
    EXPECT_DOUBLE_EQ(flag[2].toDouble().value(), -30.0);
    const Sexp player = see[3][0];
    EXPECT_TRUE(player[1].isString());
    EXPECT_EQ(player[1].text(), "TeamB");  // without the quotes
    EXPECT_EQ(player[1].source(), "\"TeamB\"");
    EXPECT_TRUE(player[3].is("goalie"));
    EXPECT_FALSE(see[4].valid());  // out of range: invalid handle, no crash
    EXPECT_FALSE(see[4][0].valid());
    EXPECT_EQ(see[4].text(), "");
    int n = 0;
    for (Sexp child : see) {
        (void)child;
        ++n;
    }
    EXPECT_EQ(n, 4);
}

TEST(Sexp, FindByHead) {
    const auto doc = parseOk("(sense_body 3 (view_mode high normal) (stamina 8000 1 130600))");
    const Sexp m = doc.roots()[0];
    EXPECT_EQ(m.find("stamina")[1].text(), "8000");
    EXPECT_EQ(m.find("view_mode")[2].text(), "normal");
    EXPECT_FALSE(m.find("arm").valid());
}

TEST(Sexp, SeveralTopLevelExpressions) {
    const std::string text = "(turn 30)(say \"hi there\") (done)";
    const auto doc = parseOk(text);
    ASSERT_EQ(doc.roots().size(), 3u);
    EXPECT_EQ(doc.roots()[0].head(), "turn");
    EXPECT_EQ(doc.roots()[1][1].text(), "hi there");
    EXPECT_EQ(doc.roots()[2].head(), "done");
    EXPECT_EQ(doc.roots()[2].offset(), text.find("(done)"));
}

TEST(Sexp, EmptyInputHasNoRoots) {
    EXPECT_TRUE(parseOk("").roots().empty());
    EXPECT_TRUE(parseOk("  \n\t ").roots().empty());
}

TEST(Sexp, NulEndsTheDatagram) {
    const std::string text("(think)\0garbage((", 17);
    const auto doc = parseOk(text);
    ASSERT_EQ(doc.roots().size(), 1u);
    EXPECT_EQ(doc.text(), "(think)");
}

TEST(Sexp, HandlesStayValidAfterMove) {
    auto doc = parseOk("(a (b c))");
    SexpDocument moved = std::move(doc);
    EXPECT_EQ(moved.roots()[0][1].head(), "b");
    EXPECT_EQ(moved.roots()[0][1][1].text(), "c");
}

TEST(SexpErrors, UnexpectedClose) {
    const auto e = parseErr("(a b))");
    EXPECT_EQ(e.offset, 5u);
    EXPECT_NE(e.message.find("unexpected ')'"), std::string::npos);
}

TEST(SexpErrors, AtomOutsideAList) {
    const auto e = parseErr("(a) b");
    EXPECT_EQ(e.offset, 4u);
    EXPECT_NE(e.message.find("expected '('"), std::string::npos);
    EXPECT_EQ(parseErr("\x01(a)").offset, 0u);
}

TEST(SexpErrors, UnterminatedString) {
    const auto e = parseErr("(say \"abc)");
    EXPECT_EQ(e.offset, 5u);
    EXPECT_NE(e.message.find("unterminated string"), std::string::npos);
}

TEST(SexpErrors, InvalidByteInString) {
    const auto e = parseErr("(say \"a\x01z\")");
    EXPECT_EQ(e.offset, 7u);
    EXPECT_NE(e.message.find("0x01"), std::string::npos);
}

TEST(SexpErrors, InvalidByteInList) {
    const auto e = parseErr("(a \xff)");
    EXPECT_EQ(e.offset, 3u);
    EXPECT_NE(e.message.find("0xff"), std::string::npos);
}

TEST(SexpErrors, UnterminatedListPointsAtTheEnd) {
    const auto e = parseErr("(a (b c)");
    EXPECT_EQ(e.offset, 8u);
    EXPECT_NE(e.message.find("opened at byte 0"), std::string::npos);
}

TEST(SexpErrors, DepthLimit) {
    const size_t max = SexpDocument::kMaxDepth;
    const std::string ok = std::string(max, '(') + std::string(max, ')');
    EXPECT_TRUE(SexpDocument::parse(ok));
    const std::string deep = std::string(max + 1, '(') + std::string(max + 1, ')');
    const auto e = parseErr(deep);
    EXPECT_EQ(e.offset, max);  // the first '(' beyond the limit
    // Very deep input is rejected quickly and without recursion.
    EXPECT_FALSE(SexpDocument::parse(std::string(1'000'000, '(')));
}

TEST(SexpNumbers, AcceptedForms) {
    EXPECT_EQ(parseNumber("-0"), -0.0);
    EXPECT_TRUE(std::signbit(*parseNumber("-0")));
    EXPECT_EQ(parseNumber("1e-16"), 1e-16);
    EXPECT_EQ(parseNumber("-1.11022e-16"), -1.11022e-16);
    EXPECT_EQ(parseNumber(".5"), 0.5);
    EXPECT_EQ(parseNumber("-.5"), -0.5);
    EXPECT_EQ(parseNumber("+3"), 3.0);
    EXPECT_EQ(parseNumber("125.096"), 125.096);
    EXPECT_EQ(parseNumber("4.39805e-09"), 4.39805e-09);
}

TEST(SexpNumbers, RejectedForms) {
    for (const char* t : {"nan", "NaN", "-nan", "inf", "-inf", "+inf", "infinity", "1e400",
                          "-1e400", "", "+", "-", "e5", ".", "1.5.2", "0x10", "1e", "3a",
                          "+-3", "--3", "+ 3"}) {
        EXPECT_FALSE(parseNumber(t).has_value()) << "'" << t << "'";
    }
}

TEST(SexpNumbers, ToDoubleAndToIntCarryOffsets) {
    const auto doc = parseOk("(x 3.0 3.5 nan (l) \"7\" 1e300)");
    const Sexp x = doc.roots()[0];
    EXPECT_EQ(x[1].toInt().value(), 3);  // a real with zero fraction is an integer
    const auto half = x[2].toInt();
    ASSERT_FALSE(half);
    EXPECT_EQ(half.error().offset, 7u);
    const auto nan = x[3].toDouble();
    ASSERT_FALSE(nan);
    EXPECT_EQ(nan.error().offset, 11u);
    EXPECT_FALSE(x[4].toDouble());  // a list
    EXPECT_FALSE(x[5].toDouble());  // a string is not a number
    EXPECT_TRUE(x[6].toDouble());
    EXPECT_FALSE(x[6].toInt());  // too large for an integer
}

}  // namespace
}  // namespace fuzzball::core
