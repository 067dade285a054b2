hribench_module(util DEPS Eigen3::Eigen Threads::Threads OpenSSL::Crypto)
