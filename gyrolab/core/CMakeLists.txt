gyrolab_module(NAME core EXTERNAL Eigen3::Eigen Threads::Threads SYSTEM_INCLUDES ${PCG_INCLUDE_DIR})
