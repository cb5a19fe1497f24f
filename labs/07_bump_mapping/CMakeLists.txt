sandbox_add_lab(07_bump_mapping main.cpp bump_draw.cpp bump_inputs.cpp
                STUDENT_CPP tangents.cpp
                SOLUTION_RENAMES computeTangents=referenceComputeTangents)
