// tests/world/support.cpp: one ODE library for the whole test binary.
#include "support.h"

static categorize::world::OdeLibrary ode_library;
