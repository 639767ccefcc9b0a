# The unit tests draw noise records with known coefficients from blocks/noise (rate_noise.h).
gyrolab_module(NAME reduction DEPS core earth records EXTERNAL fmt::fmt Boost::headers Threads::Threads
               TEST_DEPS blocks)
