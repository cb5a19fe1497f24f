sandbox_add_lab(05_texture_mapping main.cpp bake.cpp lab_inputs.cpp textured_draw.cpp
                STUDENT_CPP barycentric.cpp
                SOLUTION_RENAMES barycentric=referenceBarycentric interpolate=referenceInterpolate)
