sandbox_add_lab(01_diffuse main.cpp)
