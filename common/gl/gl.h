#pragma once
// The one GL header of the project: glad2's GL 3.3 core loader. Functions are loaded
// through the current back-end's getProcAddress (see context/context.h); nothing links gl*.
#include <glad/gl.h>
