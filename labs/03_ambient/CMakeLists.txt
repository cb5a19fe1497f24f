sandbox_add_lab(03_ambient main.cpp)
