sandbox_add_lab(02_specular main.cpp)
