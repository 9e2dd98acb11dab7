/*---------------------------------------------------------------------------*\
Class
    mps::runTimeSelectionTable

Description
    Models chosen by name from a case, OpenFOAM's way: each family of models
    (free-surface criteria, pressure gradients, wave makers, function
    objects, ...) has one table from name to constructor, and each model adds
    itself to it with one line beside its own code:

        // in freeSurface/auxiliaryCell8/auxiliaryCell8.C
        const freeSurfaceCriterion::table::add<auxiliaryCell8> registration("auxiliaryCell8");

    The base class of the family names the table and the family:

        static constexpr const char* familyName = "free-surface criterion";
        using table = runTimeSelectionTable<freeSurfaceCriterion, const dictionary&, ...>;

    and its New() reads the name and calls table::New(), which constructs
    the model or, for a name that is not in the table, throws an inputError
    located at the name in the user's file, with the nearest registered name
    and the sorted list of all of them. A family's `none` (nothing to do: no
    object, no cost) is added as add<noModel>; New() then returns null.

    The tables are filled by static objects before main(), so the library
    is linked whole (CMake's WHOLE_ARCHIVE feature, src/mps/CMakeLists.txt):
    an object file that nothing else references would otherwise be dropped
    with its registration. A model not ready for production runs says why
    in its registration: add<circleFit> registration("circleFit", "...").
    modelFamilies() lists every table, for
    `mpsOvertoppingFoam -listModels` and the test that compares the
    registered names with doc/userGuide.md.
\*---------------------------------------------------------------------------*/
#pragma once

#include "io/dictionary.H"

#include <algorithm>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace mps
{

//- A family's entry `none`: the selector returns no object
struct noModel
{
};

//- A family of models as -listModels shows it
struct modelFamily
{
    std::string name;
    std::function<std::vector<std::string>()> names;
    //- Of the models registered as experimental: why, by name
    std::function<std::map<std::string, std::string>()> experimental;
};

//- Every family whose table has been filled, in the order they were first used
inline std::vector<modelFamily>& modelFamilies()
{
    static std::vector<modelFamily> families;
    return families;
}

template <class Base, class... Args> class runTimeSelectionTable
{
public:
    using constructor = std::unique_ptr<Base> (*)(Args...);

    //- The registration of one model: a static object of this type in the model's .C
    template <class Model> class add
    {
    public:
        //- `experimental`: why the model is not for production runs yet (where it falls short, and
        //  the doc that shows it); -listModels marks it and the log says it when it is chosen
        explicit add(const std::string& name, const std::string& experimental = "")
        {
            constructor make;
            if constexpr (std::is_same_v<Model, noModel>)
                make = [](Args...) -> std::unique_ptr<Base> { return nullptr; };
            else
                make = [](Args... args) -> std::unique_ptr<Base>
                { return std::make_unique<Model>(std::forward<Args>(args)...); };
            if (!entries().emplace(name, make).second)
                throw std::logic_error(std::string(Base::familyName) + " '" + name + "' registered twice");
            if (!experimental.empty()) notes()[name] = experimental;
        }
    };

    //- Registered names, sorted
    static std::vector<std::string> names()
    {
        std::vector<std::string> list;
        for (const auto& entry : entries()) list.push_back(entry.first);
        return list;
    }

    static bool found(const std::string& name) { return entries().count(name) != 0; }

    //- Construct model `name`, which dict gave under `key`. Logs the choice and the defaults the
    //  model took; an unknown name is an inputError at the key.
    static std::unique_ptr<Base> New(const std::string& name, const dictionary& dict, const std::string& key,
                                     Args... args)
    {
        const auto entry = entries().find(name);
        if (entry == entries().end())
        {
            const std::vector<std::string> valid = names();
            std::string list;
            for (const auto& v : valid) list += (list.empty() ? "" : " ") + v;
            dict.fail(key, "keyword '" + key + "': unknown " + Base::familyName + " '" + name + "'; did you mean '"
                               + nearest(name, valid) + "'? valid: (" + list + ")");
        }
        std::unique_ptr<Base> model = entry->second(std::forward<Args>(args)...);
        std::cout << "Selecting " << Base::familyName << " " << name;
        if (const auto note = notes().find(name); note != notes().end())
            std::cout << " (experimental: " << note->second << ")";
        const std::string defaults = dict.defaultsTaken();
        if (!defaults.empty()) std::cout << " (defaults: " << defaults << ")";
        std::cout << "\n";
        return model;
    }

    //- The model of parent's sub-dictionary `entry` (empty when absent), named by its `key`
    //  (defaultName when absent), for the families whose models are built from that dictionary and
    //  `rest`. The sub-dictionary's keys are checked once the model has read its own; a `none`
    //  leaves them unread, for when the model is switched on again.
    template <class... Rest>
    static std::unique_ptr<Base> select(const dictionary& parent, const std::string& entry, const std::string& key,
                                        const std::string& defaultName, Rest&&... rest)
    {
        const dictionary dict = parent.subDictOrEmpty(entry);
        std::unique_ptr<Base> model =
            New(dict.getOrDefault<std::string>(key, defaultName), dict, key, dict, std::forward<Rest>(rest)...);
        if (!model) dict.allowAll();
        dict.checkUnknownKeys();
        return model;
    }

private:
    static std::map<std::string, constructor>& entries()
    {
        static std::map<std::string, constructor> table;
        static const bool listed = (modelFamilies().push_back({Base::familyName, &names, &notes}), true);
        (void)listed;
        return table;
    }
    static std::map<std::string, std::string>& notes()
    {
        static std::map<std::string, std::string> experimental;
        return experimental;
    }
};

} // namespace mps
