sandbox_add_lab(06_environment_mapping main.cpp env_draw.cpp environments.cpp
                STUDENT_CPP cube_from_latlong.cpp
                SOLUTION_RENAMES cubeFaceDirection=referenceCubeFaceDirection
                                 cubeFacesFromLatLong=referenceCubeFacesFromLatLong)
