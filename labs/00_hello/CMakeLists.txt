sandbox_add_lab(00_hello main.cpp)
