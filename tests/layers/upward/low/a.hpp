// A lower layer including a higher one: the check must fail.
#pragma once
#include "high/b.hpp"
