// With b.cpp, a cycle within one layer: the check must fail.
#pragma once
#include "one/b.hpp"
