// clr::SceneError, the one error type of scene loading, is public:
// include/clraster/errors.hpp.
#pragma once

#include "clraster/errors.hpp"
