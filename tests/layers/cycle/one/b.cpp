#include "one/b.hpp"
#include "one/a.hpp"
