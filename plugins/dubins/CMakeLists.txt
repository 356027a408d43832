tp_add_plugin(dubins dubins_primitives.cpp)
