// taut: cable tensions for cable-driven parallel robots. The one header to include.
#pragma once

#include "taut/batch.hpp"
#include "taut/kinematics.hpp"
#include "taut/ouyang_shang.hpp"
#include "taut/solve.hpp"
#include "taut/types.hpp"
#include "taut/version.hpp"
#include "taut/workspace.hpp"
