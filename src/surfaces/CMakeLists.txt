viscon_add_module(surfaces SOURCES placeholder.cpp PUBLIC_DEPS viscon::camera)
