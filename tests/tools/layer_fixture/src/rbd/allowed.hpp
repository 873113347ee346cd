#pragma once
#include "vtank/core/types.hpp"
