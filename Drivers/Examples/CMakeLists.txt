dpm_add_driver(BouncingBall BouncingBall.cpp)
