// The world's read-outs are the plain state types of tethersim/state/, which
// the controllers use too.
#pragma once

#include "tethersim/state/sim_state.h"
