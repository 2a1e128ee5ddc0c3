// ReadLimits, the size caps of scene loading, is public: include/clraster/clraster.hpp.
#pragma once

#include "clraster/clraster.hpp"
