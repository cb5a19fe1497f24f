#pragma once
// Program::set for uniforms a shader may legitimately leave out.
//
// The labs set the same light, material and camera uniforms on every lit program, but not
// every program reads all of them: lab 01's shader reads no ks, and a student's starter
// reads nothing yet, so the compiler removes those uniforms. Program::set would warn about
// each; setIfUsed skips a name the program has no active uniform for, silently. Use
// Program::set for uniforms that must be there (uModel, uView, uProjection), so that a
// misspelt name is still reported.
#include <string>

#include "gl/gl.h"
#include "shader/program.h"

namespace sandbox::scene {

template <typename T>
void setIfUsed(const Program& program, const std::string& name, const T& value) {
    if (glGetUniformLocation(program.id(), name.c_str()) >= 0) program.set(name, value);
}

}  // namespace sandbox::scene
