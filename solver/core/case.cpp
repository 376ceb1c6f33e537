#include "core/case.hpp"
