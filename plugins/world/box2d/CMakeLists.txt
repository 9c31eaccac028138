# Box2D world: top-down 2D rigid bodies, gravity 0, ground friction through friction joints.
find_package(box2d 2.4 REQUIRED)
demir_add_plugin(box2d SOURCES box2d_world.cpp LIBRARIES box2d::box2d)
