#include "autotelic/learn/icm_net.hpp"
