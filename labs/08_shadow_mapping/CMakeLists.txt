sandbox_add_lab(08_shadow_mapping main.cpp shadow_draw.cpp light_settings.cpp ray_cast.cpp
                STUDENT_CPP light_camera.cpp
                SOLUTION_RENAMES directionalLightCamera=referenceDirectionalLightCamera
                                 spotLightCamera=referenceSpotLightCamera)
