#include "io/dictionary.H"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace mps
{

namespace
{

std::string markText(const std::string& file, const YAML::Mark& m)
{
    // yaml-cpp marks are 0-based; editors count from 1.
    if (m.line < 0)
    {
        return file;
    }
    return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string foundText(const YAML::Node& n)
{
    switch (n.Type())
    {
    case YAML::NodeType::Scalar:
        return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence:
        return "a list";
    case YAML::NodeType::Map:
        return "a dictionary";
    case YAML::NodeType::Null:
        return "nothing";
    default:
        return "an undefined value";
    }
}

template <class T> struct typeName;
template <> struct typeName<double>
{
    static constexpr const char* value = "a number";
};
template <> struct typeName<int>
{
    static constexpr const char* value = "an integer";
};
template <> struct typeName<long>
{
    static constexpr const char* value = "an integer";
};
template <> struct typeName<bool>
{
    static constexpr const char* value = "true or false";
};
template <> struct typeName<std::string>
{
    static constexpr const char* value = "a word";
};

template <class T> bool convertScalar(const YAML::Node& n, T& out)
{
    if (!n.IsScalar())
    {
        return false;
    }
    try
    {
        out = n.as<T>();
        return true;
    }
    catch (const YAML::BadConversion&)
    {
        return false;
    }
}

//- A key given twice in one map, at any depth, is an error naming both places (yaml-cpp keeps
//  both entries, and a lookup would silently take the first)
void checkDuplicateKeys(const std::string& file, const YAML::Node& node, const std::string& path)
{
    if (node.IsMap())
    {
        std::map<std::string, YAML::Mark> seen;
        for (auto it = node.begin(); it != node.end(); ++it)
        {
            const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
            const auto [first, isNew] = seen.emplace(key, it->first.Mark());
            if (!isNew)
            {
                throw inputError(markText(file, it->first.Mark()) + ": keyword '" + key + "' given twice in "
                                 + (path.empty() ? "dictionary " + file : "sub-dictionary '" + path + "' of " + file)
                                 + ": first at " + markText(file, first->second) + "; keep one of them");
            }
            checkDuplicateKeys(file, it->second, path.empty() ? key : path + "." + key);
        }
    }
    else if (node.IsSequence())
    {
        for (std::size_t k = 0; k < node.size(); ++k)
            checkDuplicateKeys(file, node[k], path + "[" + std::to_string(k) + "]");
    }
}

std::string sortedList(std::vector<std::string> words)
{
    std::sort(words.begin(), words.end());
    std::string list;
    for (const auto& w : words) list += (list.empty() ? "" : " ") + w;
    return list;
}

//- A value as the log writes it: a scalar as it is, a list in flow style
std::string valueText(const YAML::Node& n)
{
    if (n.IsScalar()) return n.Scalar();
    YAML::Emitter out;
    out << YAML::Flow << n;
    return out.c_str();
}

//- Does the case's sub-dictionary choose another model (`type`) than the preset's? Then it
//  replaces the preset's whole instead of being merged with it
bool anotherModel(const YAML::Node& own, const YAML::Node& preset)
{
    return own.IsMap() && preset.IsMap() && own["type"].IsDefined() && preset["type"].IsDefined()
           && valueText(own["type"]) != valueText(preset["type"]);
}

} // namespace

std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t up = row[j];
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1]))
                              == std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::string nearest(const std::string& word, const std::vector<std::string>& valid)
{
    std::string best;
    std::size_t bestDistance = std::string::npos;
    for (const std::string& v : valid)
    {
        const std::size_t d = editDistance(word, v);
        if (d < bestDistance)
        {
            bestDistance = d;
            best = v;
        }
    }
    return best;
}

dictionary::dictionary(std::shared_ptr<const sourceFile> file, YAML::Node node, std::string path)
    : file_(std::move(file)), node_(std::move(node)), path_(std::move(path)),
      known_(std::make_shared<std::set<std::string>>()),
      defaults_(std::make_shared<std::vector<std::pair<std::string, std::string>>>())
{
}

void dictionary::recordDefault(const std::string& key, const std::string& value) const
{
    for (const auto& entry : *defaults_)
        if (entry.first == key) return;
    defaults_->emplace_back(key, value);
}

std::string dictionary::defaultsTaken() const
{
    std::string list;
    for (const auto& [key, value] : *defaults_) list += (list.empty() ? "" : ", ") + key + " " + value;
    return list;
}

template <class T> std::string dictionary::text(const T& value)
{
    std::ostringstream os;
    if constexpr (std::is_same_v<T, vector>)
    {
        os << "(" << value[0];
        for (int d = 1; d < nDim; ++d) os << " " << value[d];
        os << ")";
    }
    else if constexpr (std::is_same_v<T, bool>)
        os << (value ? "true" : "false");
    else
        os << value;
    return os.str();
}

template std::string dictionary::text<double>(const double&);
template std::string dictionary::text<int>(const int&);
template std::string dictionary::text<long>(const long&);
template std::string dictionary::text<bool>(const bool&);
template std::string dictionary::text<std::string>(const std::string&);
template std::string dictionary::text<vector>(const vector&);

dictionary dictionary::parse(const std::string& text, const std::string& displayName)
{
    auto file = std::make_shared<const sourceFile>(sourceFile{displayName});
    YAML::Node root;
    try
    {
        root = YAML::Load(text);
    }
    catch (const YAML::ParserException& e)
    {
        throw inputError(markText(displayName, e.mark) + ": YAML syntax error: " + e.msg);
    }
    if (root.IsNull())
    {
        root = YAML::Node(YAML::NodeType::Map);
    }
    if (!root.IsMap())
    {
        throw inputError(markText(displayName, root.Mark())
                         + ": expected a dictionary of 'keyword: value' entries, found " + foundText(root));
    }
    checkDuplicateKeys(displayName, root, "");
    return dictionary(file, root, "");
}

std::filesystem::path dictionary::presetDirectory()
{
    const char* project = std::getenv("MPS_PROJECT_DIR");
    return std::filesystem::path(project && *project ? project : MPS_DEFAULT_PROJECT_DIR) / "etc" / "schemes";
}

dictionary dictionary::read(const std::filesystem::path& caseDir, const std::string& relativePath)
{
    const std::filesystem::path full = caseDir / relativePath;
    std::ifstream in(full);
    if (!in)
    {
        throw inputError(full.string() + ": cannot open dictionary " + relativePath
                         + " (no such file or not readable)");
    }
    std::stringstream text;
    text << in.rdbuf();
    dictionary d = parse(text.str(), relativePath);
    if (!d.ownFound("scheme")) return d;

    // The preset the case names, under the case's own entries
    const std::string name = d.get<std::string>("scheme");
    std::vector<std::string> valid;
    if (std::filesystem::is_directory(presetDirectory()))
        for (const auto& entry : std::filesystem::directory_iterator(presetDirectory()))
            if (entry.is_regular_file()) valid.push_back(entry.path().filename().string());
    if (std::find(valid.begin(), valid.end(), name) == valid.end())
    {
        d.fail("scheme", "keyword 'scheme': unknown scheme '" + name + "'"
                             + (valid.empty() ? "; no presets in etc/schemes of the project"
                                              : "; did you mean '" + nearest(name, valid) + "'? valid: ("
                                                    + sortedList(valid) + ")"));
    }
    std::ifstream presetFile(presetDirectory() / name);
    std::stringstream presetText;
    presetText << presetFile.rdbuf();
    const dictionary preset = parse(presetText.str(), "etc/schemes/" + name);
    if (preset.ownFound("scheme")) preset.fail("scheme", "keyword 'scheme': a preset names no other preset");
    d.layOver(preset);
    d.presetName_ = name;
    return d;
}

void dictionary::layOver(const dictionary& presetLayer)
{
    preset_ = std::make_shared<dictionary>(presetLayer);
    preset_->known_ = known_;
    preset_->defaults_ = defaults_;
}

bool dictionary::found(const std::string& key) const { return ownFound(key) || (preset_ && preset_->found(key)); }

YAML::Node dictionary::valueNode(const std::string& key) const
{
    allow(key);
    if (!found(key))
    {
        fail("keyword '" + key + "' is undefined in " + describe(""));
    }
    return node_[key];
}

std::string dictionary::describe(const std::string&) const
{
    return path_.empty() ? "dictionary " + file_->name : "sub-dictionary '" + path_ + "' of " + file_->name;
}

std::string dictionary::where() const { return markText(file_->name, node_.Mark()); }

std::string dictionary::where(const std::string& key) const
{
    if (const dictionary* p = preset(key)) return p->where(key);
    if (node_.IsMap())
    {
        for (auto it = node_.begin(); it != node_.end(); ++it)
        {
            if (it->first.Scalar() == key)
            {
                return markText(file_->name, it->second.IsNull() ? it->first.Mark() : it->second.Mark());
            }
        }
    }
    return where();
}

void dictionary::fail(const std::string& key, const std::string& message) const
{
    throw inputError(where(key) + ": " + message);
}

void dictionary::fail(const std::string& message) const { throw inputError(where() + ": " + message); }

template <class T> T dictionary::get(const std::string& key) const
{
    if (const dictionary* p = preset(key))
    {
        allow(key);
        return p->get<T>(key);
    }
    const YAML::Node n = valueNode(key);
    if constexpr (std::is_same_v<T, vector>)
    {
        vector v;
        bool ok = n.IsSequence() && n.size() == std::size_t(nDim);
        for (int d = 0; ok && d < nDim; ++d)
        {
            ok = convertScalar(n[d], v[d]);
        }
        if (!ok)
        {
            fail(key, "keyword '" + key + "': expected a list of " + std::to_string(nDim) + " numbers, found "
                          + foundText(n));
        }
        return v;
    }
    else if constexpr (std::is_same_v<T, std::vector<vector>>)
    {
        if (!n.IsSequence())
        {
            fail(key, "keyword '" + key + "': expected a list of points, found " + foundText(n));
        }
        std::vector<vector> points;
        for (std::size_t k = 0; k < n.size(); ++k)
        {
            vector v;
            bool ok = n[k].IsSequence() && n[k].size() == std::size_t(nDim);
            for (int d = 0; ok && d < nDim; ++d)
            {
                ok = convertScalar(n[k][d], v[d]);
            }
            if (!ok)
            {
                throw inputError(markText(file_->name, n[k].Mark()) + ": keyword '" + key + "', point "
                                 + std::to_string(k + 1) + ": expected a list of " + std::to_string(nDim)
                                 + " numbers, found " + foundText(n[k]));
            }
            points.push_back(v);
        }
        return points;
    }
    else if constexpr (std::is_same_v<T, std::vector<double>>)
    {
        if (!n.IsSequence())
        {
            fail(key, "keyword '" + key + "': expected a list of numbers, found " + foundText(n));
        }
        std::vector<double> values(n.size());
        for (std::size_t k = 0; k < n.size(); ++k)
        {
            if (!convertScalar(n[k], values[k]))
            {
                throw inputError(markText(file_->name, n[k].Mark()) + ": keyword '" + key + "', entry "
                                 + std::to_string(k + 1) + ": expected a number, found " + foundText(n[k]));
            }
        }
        return values;
    }
    else
    {
        T value{};
        if (!convertScalar(n, value))
        {
            fail(key, "keyword '" + key + "': expected " + typeName<T>::value + ", found " + foundText(n));
        }
        return value;
    }
}

template double dictionary::get<double>(const std::string&) const;
template int dictionary::get<int>(const std::string&) const;
template long dictionary::get<long>(const std::string&) const;
template bool dictionary::get<bool>(const std::string&) const;
template std::string dictionary::get<std::string>(const std::string&) const;
template vector dictionary::get<vector>(const std::string&) const;
template std::vector<vector> dictionary::get<std::vector<vector>>(const std::string&) const;
template std::vector<double> dictionary::get<std::vector<double>>(const std::string&) const;

std::vector<std::string> dictionary::getWords(const std::string& key) const
{
    if (const dictionary* p = preset(key))
    {
        allow(key);
        return p->getWords(key);
    }
    const YAML::Node n = valueNode(key);
    if (!n.IsSequence()) fail(key, "keyword '" + key + "': expected a list of words, found " + foundText(n));
    std::vector<std::string> words;
    for (std::size_t k = 0; k < n.size(); ++k)
    {
        if (!n[k].IsScalar())
            throw inputError(markText(file_->name, n[k].Mark()) + ": keyword '" + key + "', entry "
                             + std::to_string(k + 1) + ": expected a word, found " + foundText(n[k]));
        words.push_back(n[k].Scalar());
    }
    return words;
}

std::string dictionary::whereEntry(const std::string& key, std::size_t k) const
{
    if (const dictionary* p = preset(key)) return p->whereEntry(key, k);
    const YAML::Node n = ownFound(key) ? node_[key] : YAML::Node();
    if (n.IsSequence() && k < n.size()) return markText(file_->name, n[k].Mark());
    return where(key);
}

std::vector<std::string> dictionary::getChoices(const std::string& key, const std::vector<std::string>& valid) const
{
    const std::vector<std::string> words = getWords(key);
    for (std::size_t k = 0; k < words.size(); ++k)
    {
        if (std::find(valid.begin(), valid.end(), words[k]) == valid.end())
        {
            throw inputError(whereEntry(key, k) + ": keyword '" + key + "', entry " + std::to_string(k + 1)
                             + ": unknown value '" + words[k] + "'; did you mean '" + nearest(words[k], valid)
                             + "'? valid: (" + sortedList(valid) + ")");
        }
    }
    return words;
}

std::string dictionary::getChoice(const std::string& key, const std::vector<std::string>& valid,
                                  const std::optional<std::string>& defaultValue) const
{
    if (!found(key) && defaultValue)
    {
        allow(key);
        return *defaultValue;
    }
    const std::string value = get<std::string>(key);
    if (std::find(valid.begin(), valid.end(), value) == valid.end())
    {
        fail(key, "keyword '" + key + "': unknown value '" + value + "'; did you mean '" + nearest(value, valid)
                      + "'? valid: (" + sortedList(valid) + ")");
    }
    return value;
}

dictionary dictionary::subDict(const std::string& key) const
{
    if (const dictionary* p = preset(key))
    {
        allow(key);
        return p->subDict(key);
    }
    const YAML::Node n = valueNode(key);
    if (!n.IsMap())
    {
        fail(key, "keyword '" + key + "': expected a dictionary, found " + foundText(n));
    }
    dictionary sub(file_, n, path_.empty() ? key : path_ + "." + key);
    if (preset_ && preset_->found(key) && preset_->node_[key].IsMap())
    {
        // Merged entry by entry, unless the case chose another model than the preset's
        if (!anotherModel(n, preset_->node_[key])) sub.layOver(preset_->subDict(key));
    }
    return sub;
}

dictionary dictionary::subDictOrEmpty(const std::string& key) const
{
    if (found(key))
    {
        return subDict(key);
    }
    allow(key);
    return dictionary(file_, YAML::Node(YAML::NodeType::Map), path_.empty() ? key : path_ + "." + key);
}

std::vector<std::string> dictionary::keys() const
{
    std::vector<std::string> result;
    for (auto it = node_.begin(); it != node_.end(); ++it)
    {
        result.push_back(it->first.Scalar());
    }
    if (preset_)
        for (const std::string& key : preset_->keys())
            if (!ownFound(key)) result.push_back(key);
    return result;
}

std::vector<dictionary> dictionary::getList(const std::string& key) const
{
    if (const dictionary* p = preset(key))
    {
        allow(key);
        return p->getList(key);
    }
    const YAML::Node n = valueNode(key);
    if (!n.IsSequence())
    {
        fail(key, "keyword '" + key + "': expected a list, found " + foundText(n));
    }
    std::vector<dictionary> result;
    for (std::size_t k = 0; k < n.size(); ++k)
    {
        if (!n[k].IsMap())
        {
            throw inputError(markText(file_->name, n[k].Mark()) + ": keyword '" + key + "', entry "
                             + std::to_string(k + 1) + ": expected a dictionary, found " + foundText(n[k]));
        }
        result.push_back(
            dictionary(file_, n[k], (path_.empty() ? key : path_ + "." + key) + "[" + std::to_string(k) + "]"));
    }
    return result;
}

void dictionary::rejectRenamed(const std::string& oldKey, const std::string& howItIsWrittenNow) const
{
    if (found(oldKey)) fail(oldKey, "keyword '" + oldKey + "': " + howItIsWrittenNow);
}

void dictionary::allowAll() const
{
    for (auto it = node_.begin(); it != node_.end(); ++it) allow(it->first.Scalar());
    if (preset_) preset_->allowAll();
}

void dictionary::checkUnknownKeys() const
{
    const std::vector<std::string> valid(known_->begin(), known_->end());
    for (auto it = node_.begin(); it != node_.end(); ++it)
    {
        const std::string key = it->first.Scalar();
        if (!known_->count(key))
        {
            std::string message = "unknown keyword '" + key + "' in " + describe("");
            if (!valid.empty())
            {
                std::string list;
                for (const auto& v : valid) list += (list.empty() ? "" : " ") + v;
                message += "; did you mean '" + nearest(key, valid) + "'? valid: (" + list + ")";
            }
            throw inputError(markText(file_->name, it->first.Mark()) + ": " + message);
        }
    }
    if (preset_) preset_->checkUnknownKeys();
}

namespace
{
//- The preset's entries under path as the case runs them, then the case's own additions
void reportEntries(std::ostream& os, const YAML::Node& preset, const YAML::Node& own, const std::string& path)
{
    for (auto it = preset.begin(); it != preset.end(); ++it)
    {
        const std::string key = it->first.Scalar();
        const std::string name = path.empty() ? key : path + "." + key;
        const YAML::Node& theirs = it->second;
        // (a key a map lacks gives a node that is neither defined nor safe to ask for its type)
        const bool caseHasIt = own.IsMap() && own[key].IsDefined();
        const YAML::Node mine = caseHasIt ? own[key] : YAML::Node();
        if (theirs.IsMap())
        {
            if (anotherModel(mine, theirs))
            {
                os << "    " << name << ": the case's own (type " << valueText(mine["type"])
                   << "), in place of the scheme's (type " << valueText(theirs["type"]) << "):\n";
                for (auto sub = mine.begin(); sub != mine.end(); ++sub)
                    os << "    " << name << "." << sub->first.Scalar() << " " << valueText(sub->second) << "\n";
            }
            else
                reportEntries(os, theirs, mine.IsMap() ? mine : YAML::Node(YAML::NodeType::Map), name);
            continue;
        }
        if (caseHasIt && !mine.IsMap() && valueText(mine) != valueText(theirs))
            os << "    " << name << " " << valueText(mine) << " (the case's; the scheme's " << valueText(theirs)
               << ")\n";
        else
            os << "    " << name << " " << valueText(theirs) << "\n";
    }
    if (!own.IsMap()) return;
    for (auto it = own.begin(); it != own.end(); ++it)
    {
        const std::string key = it->first.Scalar();
        if (preset[key].IsDefined() || (path.empty() && key == "scheme")) continue;
        const std::string name = path.empty() ? key : path + "." + key;
        if (it->second.IsMap())
            for (auto sub = it->second.begin(); sub != it->second.end(); ++sub)
                os << "    " << name << "." << sub->first.Scalar() << " " << valueText(sub->second)
                   << " (the case adds)\n";
        else
            os << "    " << name << " " << valueText(it->second) << " (the case adds)\n";
    }
}
} // namespace

std::string dictionary::presetReport() const
{
    if (presetName_.empty()) return "";
    std::ostringstream os;
    os << "Scheme " << presetName_ << " (etc/schemes/" << presetName_ << "), as " << file_->name << " runs it:\n";
    reportEntries(os, preset_->node_, node_, "");
    return os.str();
}

} // namespace mps
