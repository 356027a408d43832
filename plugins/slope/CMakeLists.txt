tp_add_plugin(slope slope_cost.cpp)
