// The scene model is public: include/clraster/scene.hpp.
#pragma once

#include "clraster/scene.hpp"
