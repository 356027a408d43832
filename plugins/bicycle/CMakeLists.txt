tp_add_plugin(bicycle bicycle_primitives.cpp)
