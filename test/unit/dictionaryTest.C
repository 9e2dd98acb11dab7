// Dictionary mistakes are reported with file:line:column, what was found and what was expected.
#include "io/dictionary.H"

#include "inputErrorOf.H"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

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

namespace
{
//- A project with the preset etc/schemes/demo and a case whose system/mpsSchemes is `text`;
//  MPS_PROJECT_DIR points at the project while the object lives
struct presetCase
{
    std::filesystem::path project = std::filesystem::temp_directory_path() / "mpsDictionaryPreset";
    std::string previous;
    explicit presetCase(const std::string& text)
    {
        std::filesystem::remove_all(project);
        std::filesystem::create_directories(project / "etc/schemes");
        std::filesystem::create_directories(project / "case/system");
        std::ofstream(project / "etc/schemes/demo") << "# a preset\n"
                                                       "radii: {numberDensity: 2.1, laplacian: 3.1}\n"
                                                       "regularisation:\n"
                                                       "  type: shifting\n"
                                                       "  coefficient: 0.1\n"
                                                       "  surface: fixed\n"
                                                       "velocityFilter: {type: leastSquares, viscosity: abc}\n";
        std::ofstream(project / "case/system/mpsSchemes") << text;
        if (const char* p = std::getenv("MPS_PROJECT_DIR")) previous = p;
        setenv("MPS_PROJECT_DIR", project.c_str(), 1);
    }
    ~presetCase()
    {
        if (previous.empty())
            unsetenv("MPS_PROJECT_DIR");
        else
            setenv("MPS_PROJECT_DIR", previous.c_str(), 1);
        std::filesystem::remove_all(project);
    }
    dictionary read() const { return dictionary::read(project / "case", "system/mpsSchemes"); }
};
} // namespace

// `scheme: NAME`: the preset's entries where the case has none, the case's one by one where it has
// them, at any depth; the log names each and what the case changed.
TEST(dictionary, schemePresetUnderTheCasesEntries)
{
    const presetCase c("scheme: demo\nregularisation:\n  coefficient: 0.2\ndomain: {leaving: remove}\n");
    const dictionary d = c.read();
    EXPECT_DOUBLE_EQ(d.subDict("radii").get<double>("laplacian"), 3.1);
    const dictionary shift = d.subDict("regularisation");
    EXPECT_EQ(shift.get<std::string>("type"), "shifting");
    EXPECT_DOUBLE_EQ(shift.get<double>("coefficient"), 0.2);
    EXPECT_EQ(shift.get<std::string>("surface"), "fixed");
    EXPECT_EQ(d.subDict("domain").get<std::string>("leaving"), "remove");
    const std::string report = d.presetReport();
    EXPECT_NE(report.find("Scheme demo (etc/schemes/demo)"), std::string::npos) << report;
    EXPECT_NE(report.find("radii.numberDensity 2.1\n"), std::string::npos) << report;
    EXPECT_NE(report.find("regularisation.coefficient 0.2 (the case's; the scheme's 0.1)"), std::string::npos)
        << report;
    EXPECT_NE(report.find("domain.leaving remove (the case adds)"), std::string::npos) << report;
    EXPECT_EQ(dictionary::parse("a: 1\n", "x").presetReport(), "");
}

// A mistake is reported in the file it is in; another model in the case replaces the preset's
// sub-dictionary whole, so that the preset's entries for its own model are no error.
TEST(dictionary, schemePresetMistakesNameTheirFile)
{
    {
        const presetCase c("scheme: demo\n");
        const dictionary d = c.read();
        const std::string bad = test::inputErrorOf([&] { d.subDict("velocityFilter").get<double>("viscosity"); });
        EXPECT_NE(bad.find("etc/schemes/demo:7:"), std::string::npos) << bad;
        const std::string unknown = test::inputErrorOf(
            [&]
            {
                const dictionary r = d.subDict("regularisation");
                r.get<std::string>("type");
                r.get<double>("coefficient");
                r.checkUnknownKeys();
            });
        EXPECT_NE(unknown.find("etc/schemes/demo:6:3: unknown keyword 'surface'"), std::string::npos) << unknown;
    }
    {
        const presetCase c("scheme: demo\nregularisation:\n  type: collision\n  distance: 0.5\n");
        const dictionary r = c.read().subDict("regularisation");
        EXPECT_EQ(r.get<std::string>("type"), "collision");
        EXPECT_FALSE(r.found("coefficient"));
        r.get<double>("distance");
        EXPECT_NO_THROW(r.checkUnknownKeys());
        EXPECT_NE(c.read().presetReport().find("regularisation: the case's own (type collision)"), std::string::npos);
    }
    {
        const presetCase c("scheme: dmeo\n");
        const std::string unknown = test::inputErrorOf([&] { c.read(); });
        EXPECT_NE(unknown.find("system/mpsSchemes:1:9: keyword 'scheme': unknown scheme 'dmeo'; did you mean 'demo'?"),
                  std::string::npos)
            << unknown;
    }
}
