/*---------------------------------------------------------------------------*\
Class
    mps::blowUp

Description
    A run that cannot go on: a non-finite state, a particle leaving the
    domain, a pressure solve that breaks down. what() is the diagnosis (which
    particle, which time, which limit); the solver writes the last good state
    and stops with it.
\*---------------------------------------------------------------------------*/
#pragma once

#include <stdexcept>

namespace mps
{

class blowUp : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

} // namespace mps
