// Dictionary mistakes are reported with file:line:column, what was found and what was expected.
#include "io/dictionary.H"

#include "inputErrorOf.H"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace mps;

TEST(dictionary, malformedYamlGivesLine)
{
    const auto what =
        test::inputErrorOf([] { dictionary::parse("endTime: 1\ndeltaT: [1, 2\nfoo: 3\n", "system/controlDict"); });
    EXPECT_NE(what.find("system/controlDict:"), std::string::npos) << what;
    EXPECT_NE(what.find("YAML syntax error"), std::string::npos) << what;
}

TEST(dictionary, unknownKeyNamesNearestValidKey)
{
    const auto what = test::inputErrorOf(
        []
        {
            const auto d = dictionary::parse("endTime: 1\nwriteIntervall: 0.1\n", "system/controlDict");
            d.get<double>("endTime");
            d.getOrDefault<double>("writeInterval", 0.05);
            d.checkUnknownKeys();
        });
    EXPECT_NE(what.find("system/controlDict:2:1"), std::string::npos) << what;
    EXPECT_NE(what.find("writeIntervall"), std::string::npos) << what;
    EXPECT_NE(what.find("writeInterval"), std::string::npos) << what;
}

TEST(dictionary, wrongTypeSaysWhatWasExpected)
{
    const auto what = test::inputErrorOf(
        []
        {
            const auto d = dictionary::parse("radii:\n  laplacian: three\n", "system/mpsSchemes");
            d.subDict("radii").get<double>("laplacian");
        });
    EXPECT_NE(what.find("system/mpsSchemes:2:14"), std::string::npos) << what;
    EXPECT_NE(what.find("laplacian"), std::string::npos) << what;
    EXPECT_NE(what.find("three"), std::string::npos) << what;
    EXPECT_NE(what.find("number"), std::string::npos) << what;
}

TEST(dictionary, missingKeyAndBadChoice)
{
    const auto d = dictionary::parse("stopAt: endtime\n", "system/controlDict");
    const auto missing = test::inputErrorOf([&] { d.get<double>("endTime"); });
    EXPECT_NE(missing.find("system/controlDict"), std::string::npos) << missing;
    EXPECT_NE(missing.find("endTime"), std::string::npos) << missing;
    const auto choice = test::inputErrorOf([&] { d.getChoice("stopAt", {"endTime", "writeNow", "noWriteNow"}); });
    EXPECT_NE(choice.find("system/controlDict:1:9"), std::string::npos) << choice;
    EXPECT_NE(choice.find("endTime"), std::string::npos) << choice;
}

// A list of words: each entry checked, the error at the entry's line and column.
TEST(dictionary, listOfChoices)
{
    const auto d = dictionary::parse("writeFields: [pressure, spray]\nbad: [pressure, sprya]\nword: spray\n",
                                     "system/controlDict");
    const std::vector<std::string> valid{"pressure", "spray", "normal"};
    EXPECT_EQ(d.getChoices("writeFields", valid), (std::vector<std::string>{"pressure", "spray"}));
    const auto wrong = test::inputErrorOf([&] { d.getChoices("bad", valid); });
    EXPECT_NE(wrong.find("system/controlDict:2:17"), std::string::npos) << wrong;
    EXPECT_NE(wrong.find("entry 2"), std::string::npos) << wrong;
    EXPECT_NE(wrong.find("did you mean 'spray'"), std::string::npos) << wrong;
    const auto notAList = test::inputErrorOf([&] { d.getChoices("word", valid); });
    EXPECT_NE(notAList.find("expected a list"), std::string::npos) << notAList;
}

TEST(dictionary, missingFileNamesThePath)
{
    const auto what = test::inputErrorOf([] { dictionary::read("noSuchCase", "system/controlDict"); });
    EXPECT_NE(what.find("noSuchCase/system/controlDict"), std::string::npos) << what;
}

TEST(dictionary, readsValuesOfEveryKind)
{
    const auto d = dictionary::parse("a: 1.5\nb: 3\nc: true\nd: word\ne: [0, -9.81]\nf: {g: 2}\n", "test");
    EXPECT_EQ(d.get<double>("a"), 1.5);
    EXPECT_EQ(d.get<int>("b"), 3);
    EXPECT_TRUE(d.get<bool>("c"));
    EXPECT_EQ(d.get<std::string>("d"), "word");
    EXPECT_EQ(d.get<vector>("e").y(), -9.81);
    EXPECT_EQ(d.subDict("f").get<int>("g"), 2);
    EXPECT_EQ(d.getOrDefault<double>("h", 7.0), 7.0);
    EXPECT_NO_THROW(d.checkUnknownKeys());
}

TEST(dictionary, nearestWord)
{
    EXPECT_EQ(nearest("adjustTimestep", {"adjustTimeStep", "maxCo", "maxDeltaT"}), "adjustTimeStep");
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
}

// A key given twice, at the top or in a sub-dictionary or a list entry, is an error naming both
// places: a parser alone keeps both and a lookup takes the first.
TEST(dictionary, keyGivenTwiceNamesBothLines)
{
    const auto top =
        test::inputErrorOf([] { dictionary::parse("endTime: 1\ndeltaT: 0.1\nendTime: 2\n", "system/controlDict"); });
    EXPECT_NE(top.find("system/controlDict:3:1: keyword 'endTime' given twice"), std::string::npos) << top;
    EXPECT_NE(top.find("first at system/controlDict:1:1"), std::string::npos) << top;
    const auto nested = test::inputErrorOf(
        [] { dictionary::parse("fluid:\n  - {name: a, type: box, name: b}\n", "system/particleDict"); });
    EXPECT_NE(nested.find("keyword 'name' given twice in sub-dictionary 'fluid[0]'"), std::string::npos) << nested;
    EXPECT_NO_THROW(dictionary::parse("a: {x: 1}\nb: {x: 1}\n", "same key in two dictionaries"));
}
