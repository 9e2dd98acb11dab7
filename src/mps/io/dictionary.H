/*---------------------------------------------------------------------------*\
Class
    mps::dictionary

Description
    A YAML dictionary of a case (system/controlDict, constant/g, ...) read
    with yaml-cpp. Every read goes through get / getOrDefault / getChoice so
    that a mistake is reported once, in one form:

        system/controlDict:12:9: keyword 'deltaT': expected a number, found 'abc'

    Every key that is asked for, found or not, becomes a valid key of the
    dictionary; checkUnknownKeys() then rejects anything else in the file and
    names the nearest valid key, so a typo never falls back to a default.

    A file whose top level has `scheme: NAME` takes every entry it does not
    set itself from the preset etc/schemes/NAME of the project (as OpenFOAM's
    #includeEtc): the case's entries override the preset's one by one, at any
    depth, except that a sub-dictionary whose `type` differs from the
    preset's replaces the preset's whole (another model reads other
    entries). A message about an entry names the file it came from.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/types.H"

#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace mps
{

//- A mistake in the user's input. what() is the whole message, location first.
class inputError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

class dictionary
{
public:
    //- Read caseDir/relativePath (with its scheme preset, if it names one); the message of any
    //  error names relativePath.
    static dictionary read(const std::filesystem::path& caseDir, const std::string& relativePath);

    //- The directory of the scheme presets: $MPS_PROJECT_DIR/etc/schemes, or the project's
    //  etc/schemes where the environment does not say
    static std::filesystem::path presetDirectory();

    //- For the log: the scheme preset, each entry it sets as the case runs it, and the entries
    //  the case overrides or adds ("" without a preset)
    std::string presetReport() const;

    //- Parse YAML text (tests, generated dictionaries); displayName stands for the file.
    static dictionary parse(const std::string& text, const std::string& displayName);

    bool found(const std::string& key) const;

    //- A required key
    template <class T> T get(const std::string& key) const;

    //- An optional key; a default taken is recorded (defaultsTaken)
    template <class T> T getOrDefault(const std::string& key, const T& defaultValue) const
    {
        if (found(key)) return get<T>(key);
        allow(key);
        recordDefault(key, text(defaultValue));
        return defaultValue;
    }

    //- The defaults taken so far for absent keys, "key value, key value" (for the log)
    std::string defaultsTaken() const;

    //- A value as the log and the messages write it (a number in the stream's default format,
    //  a vector as "(x y)")
    template <class T> static std::string text(const T& value);

    //- A key whose value is one of a fixed set of words
    std::string getChoice(const std::string& key, const std::vector<std::string>& valid,
                          const std::optional<std::string>& defaultValue = std::nullopt) const;

    //- A key whose value is a list of words
    std::vector<std::string> getWords(const std::string& key) const;

    //- A key whose value is a list of words, each one of a fixed set (an error names the entry)
    std::vector<std::string> getChoices(const std::string& key, const std::vector<std::string>& valid) const;

    //- "file:line:column" of entry k (from 0) of a list-valued key
    std::string whereEntry(const std::string& key, std::size_t k) const;

    //- A sub-dictionary; an absent optional one is empty
    dictionary subDict(const std::string& key) const;
    dictionary subDictOrEmpty(const std::string& key) const;

    //- Keys of a map in file order (for user-named entries such as fluid blocks)
    std::vector<std::string> keys() const;

    //- Elements of a sequence-valued key, each as a dictionary
    std::vector<dictionary> getList(const std::string& key) const;

    //- Throw for the first key in this dictionary that was never asked for
    void checkUnknownKeys() const;

    //- Take every key of the file as known, unread (the entries of a model switched off)
    void allowAll() const;

    //- An entry of an earlier version of the case format is an error at it, `howItIsWrittenNow`
    //  after its name (nothing when the file does not have it)
    void rejectRenamed(const std::string& oldKey, const std::string& howItIsWrittenNow) const;

    //- "file:line:column" of this dictionary or of one of its keys
    std::string where() const;
    std::string where(const std::string& key) const;

    //- Throw an inputError located at key (or at the dictionary)
    [[noreturn]] void fail(const std::string& key, const std::string& message) const;
    [[noreturn]] void fail(const std::string& message) const;

    const std::string& fileName() const { return file_->name; }
    const YAML::Node& node() const { return node_; }

private:
    struct sourceFile
    {
        std::string name;
    };

    dictionary(std::shared_ptr<const sourceFile> file, YAML::Node node, std::string path);

    //- The key in this layer's own file (not the preset's)
    bool ownFound(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }
    //- Where the value of key comes from: the preset's layer when only it has the key
    const dictionary* preset(const std::string& key) const
    {
        return !ownFound(key) && preset_ && preset_->found(key) ? preset_.get() : nullptr;
    }
    //- Put the preset's same sub-dictionary (or top level) under this one, sharing the known keys
    void layOver(const dictionary& presetLayer);

    void allow(const std::string& key) const { known_->insert(key); }
    void recordDefault(const std::string& key, const std::string& value) const;
    YAML::Node valueNode(const std::string& key) const;
    std::string describe(const std::string& key) const;

    std::shared_ptr<const sourceFile> file_;
    YAML::Node node_;
    //- Dotted path of this dictionary inside its file ("" at the top)
    std::string path_;
    std::shared_ptr<std::set<std::string>> known_;
    //- Defaults taken, in the order they were asked for
    std::shared_ptr<std::vector<std::pair<std::string, std::string>>> defaults_;
    //- The same sub-dictionary of the scheme preset: the entries this one does not set
    std::shared_ptr<dictionary> preset_;
    //- The preset's name (top level only)
    std::string presetName_;
};

//- Edit distance, for "did you mean" suggestions
std::size_t editDistance(const std::string& a, const std::string& b);

//- The valid word nearest to word
std::string nearest(const std::string& word, const std::vector<std::string>& valid);

} // namespace mps
