#pragma once
// deliberately forbidden: core may not depend on rbd
#include "vtank/rbd/allowed.hpp"
