#pragma once
// Shared by the back-ends: load every GL 3.3 core function through a back-end's getProcAddress.
#include <string>

#include "gl/gl.h"

namespace sandbox {
void loadGLFunctions(GLADloadfunc getProcAddress, const std::string& backend);
}
