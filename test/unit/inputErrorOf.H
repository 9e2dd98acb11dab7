// The message of the inputError a piece of input handling throws, for tests of error messages.
#pragma once

#include "io/dictionary.H"

#include <functional>
#include <string>

namespace mps::test
{

//- What f throws as an inputError, or "(no error)"
inline std::string inputErrorOf(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const inputError& e)
    {
        return e.what();
    }
    return "(no error)";
}

} // namespace mps::test
