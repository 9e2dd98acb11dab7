#include "mpsSolver.H"

using namespace mps;

void mpsSolver::pressureCorrector() { projection_->apply(particles_, nearList(), list_, deltaT_, time_, timers_); }
